# Where trials come from: the synthetic-subject generator, the Project Aria MPS importer, data set statistics.
gazecast_layer(data
  SOURCES
    src/dataset_stats.cpp
    src/synth/hand_model.cpp src/synth/grasp.cpp src/synth/scene.cpp src/synth/subject.cpp
    src/synth/reach.cpp src/synth/gaze_model.cpp src/synth/generator.cpp
    src/aria/annotation.cpp src/aria/closed_loop_trajectory.cpp src/aria/csv_table.cpp src/aria/device_cpf.cpp
    src/aria/eye_gaze.cpp src/aria/hand_landmarks.cpp src/aria/hand_tracking.cpp src/aria/importer.cpp
    src/aria/wrist_and_palm_poses.cpp
  DEPENDS gazecast_core)
