# Trials and their file format, kinematics, random streams, progress lines, where the shipped data is.
gazecast_layer(core
  SOURCES src/trial.cpp src/trial_io.cpp src/kinematics.cpp src/progress.cpp src/held_frames.cpp
          src/reach_tracker.cpp src/canonical_frame.cpp src/trial_window.cpp src/data_paths.cpp src/printable.cpp
          src/grasp_offsets.cpp
  DEPENDS Eigen3::Eigen nlohmann_json::nlohmann_json)
