// Everything a forecast needs, as one model file holds it: both networks, their configurations, the
// normalisation statistics and the description of the data and training that produced them.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "gazecast/core/reach_tracker.hpp"
#include "gazecast/model/generator.hpp"
#include "gazecast/model/goal_net.hpp"
#include "gazecast/model/normalizer.hpp"
#include "gazecast/model/serving.hpp"
#include "gazecast/model/vqvae.hpp"

namespace gazecast::model {

struct ForecastModel {
  VqConfig vq_config;
  GeneratorConfig generator_config;
  Normalizer normalizer;
  OnsetConfig onset;    // how its training found reach onsets: the server's tracker, with these settings
  int lead_frames = 8;  // training sequences start up to this many frames before onset
  int max_horizon_frames = 60;  // forecasts stop here if no End came first
  double frame_rate = 30;       // of its training data, the rate its frame counts are at
  ServingParams serving;        // how the served forecast blends it with the simple rules
  std::unique_ptr<VqVae<float>> vqvae;
  std::unique_ptr<Generator<float>> generator;
  std::unique_ptr<GoalNet<float>> goal_net;  // optional: the served forecast's correction of the gaze reach
  std::string id = "untrained";
  nlohmann::json data = nlohmann::json::object();     // what it was trained on
  nlohmann::json metrics = nlohmann::json::object();  // what training and held-out evaluation measured

  // Fresh networks for the configurations, initialised from `seed`.
  static std::unique_ptr<ForecastModel> Create(const VqConfig& vq, const GeneratorConfig& generator,
                                               uint64_t seed);
  // Makes the networks read-only and fast for forecasting (ParamArena::FreezeForInference).
  void FreezeForInference();
  // Longest input, in codes, that still leaves room in the position table for the full horizon and End.
  int MaxInputCodes() const;
};

}  // namespace gazecast::model
