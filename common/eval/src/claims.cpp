#include "gazecast/eval/claims.hpp"

#include <cmath>

namespace gazecast::eval {

namespace {

const Spread* Find(const SettingResult& r, const std::string& method, int n, bool end_pose) {
  auto it = r.summary.find(method);
  if (it == r.summary.end()) return nullptr;
  const auto& by_n = end_pose ? it->second.end_pose : it->second.average;
  auto s = by_n.find(n);
  return s == by_n.end() || s->second.folds == 0 ? nullptr : &s->second;
}

}  // namespace

nlohmann::json CheckClaims(const std::vector<SettingResult>& settings) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& r : settings) {
    nlohmann::json j = nlohmann::json::object();
    std::vector<int> lengths;
    if (auto it = r.summary.find("constant_velocity"); it != r.summary.end())
      for (const auto& [n, s] : it->second.end_pose)
        if (s.folds > 0) lengths.push_back(n);
    if (lengths.empty()) {
      out[r.setting] = j;
      continue;
    }
    const int first = lengths.front(), last = lengths.back();
    for (const char* gaze : {"linear", "conv", "sum"}) {
      const Spread* g = Find(r, gaze, first, true);
      const Spread* none = Find(r, "none", first, true);
      if (!g || !none || none->mean <= 0) continue;
      j["gaze_vs_no_gaze_end_pose"][gaze] = {{"input_frames", first},
                                             {"gaze_m", g->mean},
                                             {"no_gaze_m", none->mean},
                                             {"reduction", 1.0 - g->mean / none->mean},
                                             {"at_least_25_percent", g->mean <= 0.75 * none->mean}};
    }
    for (const auto& method : kLearnedVariants)
      for (bool end : {true, false}) {
        const Spread* a = Find(r, method, first, end);
        const Spread* b = Find(r, method, last, end);
        if (!a || !b) continue;
        j["falls_with_input_frames"][method][end ? "end_pose" : "average"] = {
            {"first_m", a->mean}, {"last_m", b->mean}, {"falls", b->mean < a->mean}};
      }
    for (const auto& method : kLearnedVariants) {
      std::vector<int> beats, loses;
      for (int n : lengths) {
        const Spread* a = Find(r, method, n, true);
        const Spread* cv = Find(r, "constant_velocity", n, true);
        if (!a || !cv) continue;
        (a->mean < cv->mean ? beats : loses).push_back(n);
      }
      if (beats.empty() && loses.empty()) continue;
      j["beats_constant_velocity_end_pose"][method] = {
          {"beats_at", beats}, {"loses_at", loses}, {"at_every_length", loses.empty()}};
    }
    nlohmann::json best = nlohmann::json::object();
    for (int n : lengths) {
      std::string arg;
      double value = INFINITY;
      for (const char* fusion : {"linear", "conv", "sum"})
        if (const Spread* s = Find(r, fusion, n, true); s && s->mean < value) value = s->mean, arg = fusion;
      if (!arg.empty()) best[std::to_string(n)] = arg;
    }
    j["best_fusion_end_pose"] = best;
    // The served forecast against the better of the two rules, per length and metric (issue 10's aims: never
    // worse; 15 % lower at 8-20 frames).
    nlohmann::json served = nlohmann::json::object();
    for (int n : lengths)
      for (bool end : {true, false}) {
        const Spread* s = Find(r, "served", n, end);
        const Spread* cv = Find(r, "constant_velocity", n, end);
        const Spread* reach = Find(r, "min_jerk_reach", n, end);
        if (!s || !cv || !reach) continue;
        const double rule = std::min(cv->mean, reach->mean);
        served[end ? "end_pose" : "average"][std::to_string(n)] = {
            {"served_m", s->mean},
            {"better_rule_m", rule},
            {"reduction", rule > 0 ? 1.0 - s->mean / rule : 0.0},
            {"not_worse", s->mean <= rule}};
      }
    if (!served.empty()) j["served_vs_rules"] = served;
    out[r.setting] = j;
  }
  return out;
}

}  // namespace gazecast::eval
