// What the evaluation measures: per fold, per method, per input length, the mean end-pose and average
// palm errors over the test trials; and their spread over folds.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace gazecast::eval {

// Methods in report order: the four learned variants, the served blend, then the baselines.
inline const std::vector<std::string> kLearnedVariants = {"linear", "conv", "sum", "none"};
inline const std::vector<std::string> kBaselines = {"served", "constant_velocity", "min_jerk_reach",
                                                    "vqvae_floor"};
std::string MethodLabel(const std::string& method);  // "Linear", "No gaze", "Constant velocity", …

struct LengthErrors {
  int trials = 0;
  double end_pose = 0;             // m, mean over trials
  double average = 0;              // m
  double target_correct = 0;       // fraction of trials whose forecast names one of the trial's targets
  double out_of_distribution = 0;  // fraction of trials whose forecast is flagged out of distribution
};
using Curve = std::map<int, LengthErrors>;  // by input frames

struct FoldResult {
  std::string setting;
  int fold = 0;
  std::vector<std::string> train_subjects, test_subjects;
  std::vector<std::string> validation_subjects;  // of train_subjects: kept from the networks, fit the blend
  int train_trials = 0, test_trials = 0;
  std::map<std::string, Curve> methods;
  std::map<int, double> gaze_on_target;  // by input frames: fraction of trials, see gaze_diagnostics.hpp
  nlohmann::json training = nlohmann::json::object();  // the trainer's metrics, timings
};

struct Spread {
  int folds = 0, trials = 0;  // folds with at least one trial at this length; trials summed over them
  double mean = 0, std = 0, min = 0, max = 0;  // over folds (std: population, 0 for one fold)
};
struct MethodSummary {
  std::map<int, Spread> end_pose, average, target_correct;
};

struct SettingResult {
  std::string setting;
  std::vector<FoldResult> folds;
  std::map<std::string, MethodSummary> summary;  // filled by Summarise
};

void Summarise(SettingResult* result);

nlohmann::json ToJson(const FoldResult& fold);
nlohmann::json ToJson(const SettingResult& result);

}  // namespace gazecast::eval
