# The paper's evaluation: splits, metrics, runs, tables, claims; held-out numbers for a model file.
gazecast_layer(eval
  SOURCES src/model_evaluation.cpp src/serving_fit.cpp src/grasp_fit.cpp src/protocol.cpp src/results.cpp src/metrics.cpp src/runner.cpp src/claims.cpp
          src/gaze_diagnostics.cpp src/tables.cpp src/onset_agreement.cpp
  DEPENDS gazecast_train gazecast_predict gazecast_data)
