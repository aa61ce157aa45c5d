// One split of the evaluation: its models trained on the split's training trials only (normalisation, one
// VQ-VAE shared by the variants, one generator per variant; the last validation_subjects of them kept out of
// the networks to fit the served forecast's blend on), then every method measured on each test group.
#pragma once

#include <string>
#include <vector>

#include "gazecast/eval/protocol.hpp"
#include "gazecast/eval/results.hpp"
#include "gazecast/eval/serving_fit.hpp"
#include "gazecast/model/config.hpp"
#include "gazecast/train/trainer.hpp"

namespace gazecast::eval {

struct RunConfig {
  model::VqConfig vq;
  model::GeneratorConfig generator;  // its fusion is set per variant
  train::TrainOptions train;
  std::vector<std::string> variants = kLearnedVariants;
  std::vector<int> input_frames = {8, 12, 16, 20, 24, 28, 32, 36, 40, 44};
  int lead_frames = 0;          // input windows start this many frames before the detected onset
  int validation_subjects = 2;  // the split's last training subjects (natural name order: S99, S100; at most
                                // all but one), kept to fit the served blend on
  std::string served_variant = "linear";  // the variant the served forecast blends with the rules
  double reach_peak_speed = 0.85;         // m/s, the minimum-jerk baseline's
  ServingFitOptions serving_fit;
};

// One FoldResult per test group of the split; progress goes to config.train.progress.
std::vector<FoldResult> RunSplit(const EvalSplit& split, const RunConfig& config);

}  // namespace gazecast::eval
