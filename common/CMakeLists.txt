add_library(gazecast_common
  src/trial.cpp
  src/trial_io.cpp
  src/kinematics.cpp
  src/dataset_stats.cpp
  # synthetic subjects
  src/synth/hand_model.cpp
  src/synth/grasp.cpp
  src/synth/scene.cpp
  src/synth/subject.cpp
  src/synth/reach.cpp
  src/synth/gaze_model.cpp
  src/synth/generator.cpp
  # Aria MPS import
  src/aria/annotation.cpp
  src/aria/closed_loop_trajectory.cpp
  src/aria/csv_table.cpp
  src/aria/device_cpf.cpp
  src/aria/eye_gaze.cpp
  src/aria/hand_landmarks.cpp
  src/aria/hand_tracking.cpp
  src/aria/importer.cpp
  src/aria/wrist_and_palm_poses.cpp
)
target_include_directories(gazecast_common PUBLIC include)
target_link_libraries(gazecast_common PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
