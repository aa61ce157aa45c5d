#include "gazecast/eval/results.hpp"

#include <algorithm>
#include <cmath>

namespace gazecast::eval {

std::string MethodLabel(const std::string& m) {
  if (m == "linear") return "Linear";
  if (m == "conv") return "Convolution";
  if (m == "sum") return "Summation";
  if (m == "none") return "No gaze";
  if (m == "constant_velocity") return "Constant velocity";
  if (m == "min_jerk_reach") return "Min-jerk reach to gaze";
  if (m == "vqvae_floor") return "VQ-VAE floor";
  if (m == "served") return "Served (blend)";
  if (m == "learned") return "Learned (linear)";
  if (m == "gaze_reach") return "Min-jerk reach to gaze";
  return m;
}

namespace {

Spread Over(const std::vector<double>& values, int trials) {
  Spread s;
  s.folds = static_cast<int>(values.size());
  s.trials = trials;
  if (values.empty()) return s;
  double sum = 0, sq = 0;
  for (double v : values) sum += v, sq += v * v;
  s.mean = sum / s.folds;
  s.std = std::sqrt(std::max(0.0, sq / s.folds - s.mean * s.mean));
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  return s;
}

nlohmann::json ToJson(const Spread& s) {
  return {{"folds", s.folds}, {"trials", s.trials}, {"mean", s.mean},
          {"std", s.std},     {"min", s.min},       {"max", s.max}};
}

}  // namespace

void Summarise(SettingResult* r) {
  r->summary.clear();
  std::map<std::string, std::map<int, std::vector<double>>> end, avg, target;
  std::map<std::string, std::map<int, int>> trials;
  for (const auto& f : r->folds)
    for (const auto& [method, curve] : f.methods)
      for (const auto& [n, e] : curve) {
        trials[method][n] += e.trials;
        if (e.trials == 0) continue;
        end[method][n].push_back(e.end_pose);
        avg[method][n].push_back(e.average);
        target[method][n].push_back(e.target_correct);
      }
  for (const auto& [method, by_n] : trials)
    for (const auto& [n, count] : by_n) {
      r->summary[method].end_pose[n] = Over(end[method][n], count);
      r->summary[method].average[n] = Over(avg[method][n], count);
      r->summary[method].target_correct[n] = Over(target[method][n], count);
    }
}

nlohmann::json ToJson(const FoldResult& f) {
  nlohmann::json methods = nlohmann::json::object();
  for (const auto& [method, curve] : f.methods) {
    nlohmann::json c = nlohmann::json::object();
    for (const auto& [n, e] : curve)
      c[std::to_string(n)] = {{"trials", e.trials},
                              {"end_pose_error_m", e.end_pose},
                              {"average_error_m", e.average},
                              {"target_correct_fraction", e.target_correct},
                              {"out_of_distribution_fraction", e.out_of_distribution}};
    methods[method] = c;
  }
  nlohmann::json gaze = nlohmann::json::object();
  for (const auto& [n, v] : f.gaze_on_target) gaze[std::to_string(n)] = v;
  return {{"setting", f.setting},
          {"fold", f.fold},
          {"gaze_on_target_fraction", gaze},
          {"train_subjects", f.train_subjects},
          {"test_subjects", f.test_subjects},
          {"validation_subjects", f.validation_subjects},
          {"train_trials", f.train_trials},
          {"test_trials", f.test_trials},
          {"methods", methods},
          {"training", f.training}};
}

nlohmann::json ToJson(const SettingResult& r) {
  nlohmann::json folds = nlohmann::json::array();
  for (const auto& f : r.folds) folds.push_back(ToJson(f));
  nlohmann::json summary = nlohmann::json::object();
  for (const auto& [method, s] : r.summary) {
    auto by_length = [](const std::map<int, Spread>& spreads) {
      nlohmann::json j = nlohmann::json::object();
      for (const auto& [n, v] : spreads) j[std::to_string(n)] = ToJson(v);
      return j;
    };
    summary[method] = {{"end_pose_error_m", by_length(s.end_pose)},
                       {"average_error_m", by_length(s.average)},
                       {"target_correct_fraction", by_length(s.target_correct)}};
  }
  return {{"setting", r.setting}, {"folds", folds}, {"summary", summary}};
}

}  // namespace gazecast::eval
