// A model measured on any trials (no subject filter), as `gazecast evaluate`, `gazecast train` and
// `gazecast info --eval` report it: the served forecast, the learned one alone, constant velocity and the
// minimum-jerk reach to the gazed object on the same windows (from `lead_frames` before the detected onset;
// 0 counts as the server does), the VQ-VAE's reconstruction of the trials from their onset, and how well
// the served target probability is calibrated; and the served forecast's parts that are fitted to data (the
// timed, goal and learned reaches), each alone, as "served_part_<name>", to show which part carries it.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gazecast/eval/metrics.hpp"
#include "gazecast/model/forecast_model.hpp"
#include "gazecast/predict/served_predictor.hpp"

namespace gazecast::eval {

// Methods in report order.
inline const std::vector<std::string> kServingMethods = {"served", "learned", "constant_velocity",
                                                         "gaze_reach"};

// "served_part_<name>": each fitted part of `served` alone on the same windows.
std::map<std::string, Curve> EvaluateServedParts(const ServedPredictor& served,
                                                 const std::vector<TestTrial>& trials,
                                                 const std::vector<int>& input_frames, int lead_frames);

struct ReliabilityBin {
  int forecasts = 0;
  double mean_probability = 0, accuracy = 0;
};
struct CalibrationAt {
  int forecasts = 0;
  double accuracy = 0, mean_probability = 0, expected_calibration_error = 0;
};
// Ten equal-width probability bins; ECE = Σ_bins (forecasts / all) |accuracy − mean probability|.
struct Calibration {
  std::vector<ReliabilityBin> bins;
  CalibrationAt all;
  std::map<int, CalibrationAt> by_length;
};
Calibration MeasureCalibration(const std::vector<TargetCall>& calls);

struct ModelEvaluation {
  int trials = 0, trials_without_reach = 0;
  int lead_frames = 0;
  double reconstruction_palm_error = 0;  // m, mean over the frames from onset of the trials with a reach
  std::map<std::string, Curve> methods;
  Calibration calibration;  // of the served forecast
};

ModelEvaluation EvaluateModel(const model::ForecastModel& model, const std::vector<Trial>& trials,
                              const std::vector<int>& input_frames, int lead_frames = 0);

// {"trials", "trials_without_reach", "lead_frames", "vqvae_reconstruction_palm_error_m",
//  "methods": {NAME: {"<frames>": {"end_pose_error_m", "average_error_m", "target_correct",
//                                  "out_of_distribution_fraction", "trials"}}},
//  (a length at which no trial counts is absent),
//  "calibration": {...}}
nlohmann::json ToJson(const ModelEvaluation& e);

}  // namespace gazecast::eval
