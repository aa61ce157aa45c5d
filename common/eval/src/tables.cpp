#include "gazecast/eval/tables.hpp"

#include <cmath>
#include <set>
#include <sstream>

namespace gazecast::eval {

namespace {

std::string Fixed(double v, int digits = 4) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

const std::map<int, Spread>& Of(const MethodSummary& s, Metric metric) {
  if (metric == Metric::kEndPose) return s.end_pose;
  return metric == Metric::kAverage ? s.average : s.target_correct;
}

const std::map<int, Spread>* Rows(const SettingResult& r, const std::string& method, Metric metric) {
  auto it = r.summary.find(method);
  return it == r.summary.end() ? nullptr : &Of(it->second, metric);
}

}  // namespace

std::string MarkdownTable(const std::vector<SettingResult>& settings, const std::vector<std::string>& methods,
                          Metric metric, bool with_spread) {
  const bool higher_is_better = metric == Metric::kTargetCorrect;
  const int digits = higher_is_better ? 2 : 4;
  std::set<int> lengths;
  for (const auto& r : settings)
    for (const auto& [m, s] : r.summary)
      for (const auto& [n, v] : Of(s, metric)) lengths.insert(n);
  std::ostringstream md;
  md << "| Validation | Method |";
  for (int n : lengths) md << " " << n << " |";
  md << "\n| --- | --- |";
  for (size_t i = 0; i < lengths.size(); ++i) md << " ---: |";
  md << "\n";
  for (const auto& r : settings) {
    std::map<int, double> best;  // best gaze-fusion mean per column
    for (const char* fusion : {"linear", "conv", "sum"})
      if (const auto* rows = Rows(r, fusion, metric))
        for (const auto& [n, v] : *rows)
          if (v.folds > 0 && (!best.count(n) || (higher_is_better ? v.mean > best[n] : v.mean < best[n])))
            best[n] = v.mean;
    bool first = true;
    for (const auto& method : methods) {
      const auto* rows = Rows(r, method, metric);
      if (!rows) continue;
      md << "| " << (first ? r.setting : "") << " | " << MethodLabel(method) << " |";
      first = false;
      const bool fusion = method == "linear" || method == "conv" || method == "sum";
      for (int n : lengths) {
        auto it = rows->find(n);
        if (it == rows->end() || it->second.folds == 0) {
          md << " – |";
          continue;
        }
        const Spread& s = it->second;
        std::string cell = Fixed(s.mean, digits);
        if (fusion && best.count(n) && s.mean == best[n]) cell = "**" + cell + "**";
        if (with_spread) cell += " ± " + Fixed(s.std, 3) + " (" + std::to_string(s.folds) + ")";
        md << " " << cell << " |";
      }
      md << "\n";
    }
  }
  return md.str();
}

std::string MarkdownReport(const std::vector<SettingResult>& settings,
                           const std::vector<std::string>& methods, const nlohmann::json& run,
                           const nlohmann::json& claims) {
  std::ostringstream md;
  md << "# gazecast eval\n\n";
  md << "Position errors in m (palm distance, mean of both hands), mean over folds; input frames counted "
     << "from " << run.value("lead_frames", 0) << " frames before the detected motion onset. Bold: the "
     << "lowest of the three gaze fusions in the column.\n\n";
  md << "Configuration (`results.json` has it all): `" << run.dump() << "`\n\n";
  md << "## End-pose position error (the paper's Table II)\n\n"
     << MarkdownTable(settings, methods, Metric::kEndPose, false);
  md << "\n## Average position error\n\n" << MarkdownTable(settings, methods, Metric::kAverage, false);
  md << "\n## End-pose position error, ± standard deviation over folds (folds)\n\n"
     << MarkdownTable(settings, methods, Metric::kEndPose, true);
  md << "\n## Average position error, ± standard deviation over folds (folds)\n\n"
     << MarkdownTable(settings, methods, Metric::kAverage, true);
  md << "\n## Target object named correctly (fraction of test trials; the object nearest the forecast's end "
     << "palm is one of the trial's targets)\n\n"
     << MarkdownTable(settings, methods, Metric::kTargetCorrect, false);
  md << "\n## Gaze on the target at the end of the input (fraction of test trials, mean over folds)\n\n";
  for (const auto& r : settings) {
    std::map<int, std::pair<double, int>> sum;
    for (const auto& f : r.folds)
      for (const auto& [n, v] : f.gaze_on_target) sum[n].first += v, ++sum[n].second;
    md << "- " << r.setting << ":";
    for (const auto& [n, v] : sum) md << " " << n << ": " << Fixed(v.first / v.second, 2) << ";";
    md << "\n";
  }
  const SettingResult* in = nullptr;
  const SettingResult* out = nullptr;
  for (const auto& r : settings) {
    if (r.setting == "LOSO-in") in = &r;
    if (r.setting == "LOSO-out") out = &r;
  }
  if (in && out) {
    md << "\n## Leave one style out: end-pose error trained on other styles / trained on the same style\n\n"
       << "| method | input frames: ratio |\n| --- | --- |\n";
    for (const auto& method : methods) {
      const auto* a = Rows(*in, method, Metric::kEndPose);
      const auto* b = Rows(*out, method, Metric::kEndPose);
      if (!a || !b) continue;
      md << "| " << MethodLabel(method) << " |";
      for (const auto& [n, s] : *a)
        if (auto it = b->find(n); it != b->end() && s.folds > 0 && it->second.folds > 0 && s.mean > 0)
          md << " " << n << ": ×" << Fixed(it->second.mean / s.mean, 2) << ";";
      md << " |\n";
    }
  }
  md << "\n## Claims\n\n";
  for (const auto& r : settings) {
    if (!claims.contains(r.setting)) continue;
    const nlohmann::json& c = claims[r.setting];
    md << "- **" << r.setting << "**:";
    if (c.contains("gaze_vs_no_gaze_end_pose"))
      for (const auto& [fusion, v] : c["gaze_vs_no_gaze_end_pose"].items())
        md << " " << fusion << " vs no gaze at " << v["input_frames"].get<int>()
           << " frames: " << Fixed(v["gaze_m"].get<double>()) << " vs " << Fixed(v["no_gaze_m"].get<double>())
           << " m (" << Fixed(100 * std::abs(v["reduction"].get<double>()), 1)
           << (v["reduction"].get<double>() < 0 ? " % higher);" : " % lower);");
    if (c.contains("beats_constant_velocity_end_pose") &&
        c["beats_constant_velocity_end_pose"].contains("linear"))
      md << " linear beats constant velocity at every length: "
         << (c["beats_constant_velocity_end_pose"]["linear"]["at_every_length"].get<bool>() ? "yes" : "no")
         << " (loses at " << c["beats_constant_velocity_end_pose"]["linear"]["loses_at"].dump() << ");";
    if (c.contains("served_vs_rules"))
      for (const char* metric : {"end_pose", "average"}) {
        if (!c["served_vs_rules"].contains(metric)) continue;
        md << " served vs the better rule (" << metric << "):";
        for (const auto& [n, v] : c["served_vs_rules"][metric].items())
          md << " " << n << ": " << Fixed(100 * v["reduction"].get<double>(), 0) << " %"
             << (v["not_worse"].get<bool>() ? "" : " (worse)") << ",";
        md << ";";
      }
    if (c.contains("falls_with_input_frames") && c["falls_with_input_frames"].contains("linear"))
      md << " linear end-pose error falls from fewest to most frames: "
         << (c["falls_with_input_frames"]["linear"]["end_pose"]["falls"].get<bool>() ? "yes" : "no") << ".";
    md << "\n";
  }
  return md.str();
}

}  // namespace gazecast::eval
