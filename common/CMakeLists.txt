add_library(gazecast_common
  src/trial.cpp
  src/cli_args.cpp
  src/stop_signals.cpp
  src/trial_io.cpp
  src/kinematics.cpp
  src/dataset_stats.cpp
  # predictors
  src/predict/predictor.cpp
  src/predict/constant_velocity.cpp
  src/predict/predictor_factory.cpp
  src/predict/min_jerk_reach.cpp
  # model (VQ-VAE, transformer, training)
  src/model/arena.cpp
  src/model/layers.cpp
  src/model/linear.cpp
  src/model/conv1d.cpp
  src/model/layer_norm.cpp
  src/model/embedding.cpp
  src/model/attention.cpp
  src/model/loss.cpp
  src/model/optimizer.cpp
  src/model/config.cpp
  src/model/resblock.cpp
  src/model/vq_codec.cpp
  src/model/quantizer.cpp
  src/model/vqvae.cpp
  src/model/transformer_block.cpp
  src/model/object_encoder.cpp
  src/model/token_fusion.cpp
  src/model/generator.cpp
  src/model/sequence.cpp
  src/model/normalizer.cpp
  src/model/forecast_model.cpp
  src/model/model_file.cpp
  src/model/learned_predictor.cpp
  src/model/training_data.cpp
  src/model/trainer.cpp
  src/model/evaluate.cpp
  # evaluation (the paper's protocol: splits, metrics, runs, reports)
  src/eval/protocol.cpp
  src/eval/results.cpp
  src/eval/metrics.cpp
  src/eval/progress.cpp
  src/eval/runner.cpp
  src/eval/claims.cpp
  src/eval/gaze_diagnostics.cpp
  src/eval/tables.cpp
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
set_source_files_properties(src/predict/predictor_factory.cpp PROPERTIES
  COMPILE_DEFINITIONS GAZECAST_DEFAULT_MODEL_FILE="${PROJECT_SOURCE_DIR}/models/gazecast-default.safetensors")
target_link_libraries(gazecast_common PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)

# The DDS side: participants, typed endpoints, conversions to and from the wire types.
add_library(gazecast_dds
  src/dds/participant.cpp
  src/dds/convert.cpp
  src/dds/message_json.cpp
)
target_link_libraries(gazecast_dds PUBLIC gazecast_common gazecast_msgs)
target_compile_definitions(gazecast_dds PRIVATE GAZECAST_DEFAULT_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
