// Everything one picture shows: a device's scene at the moment of one forecast.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "gazecast/core/forecast.hpp"
#include "gazecast/core/trial.hpp"

namespace gazecast::viz {

struct ForecastView {
  Forecast forecast;          // predicted frames, end pose, target, time to contact, moving hand
  double stamp = 0.0;         // s, the newest input sample the forecast used
  double frame_period = 0.0;  // s between predicted frames
  uint32_t input_frames = 0;
  std::string model_id;
  std::string variant;
};

struct VizSnapshot {
  std::string device_id;
  int forecast_number = 0;  // 1 for the device's first forecast
  std::vector<SceneObject> objects;
  bool gaze_valid = false;
  Eigen::Vector3d gaze = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d>
      palm_trails[2];  // observed palms up to the forecast's stamp, oldest first; by Side
  ForecastView forecast;
};

}  // namespace gazecast::viz
