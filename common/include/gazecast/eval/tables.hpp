// The evaluation's Markdown: for the end-pose and the average error, a table in the layout of the paper's
// Table II (setting × method rows, input-frame columns; the lowest gaze-fusion error of a column in bold)
// of the means over folds, and the same table with the spread (± standard deviation over folds, folds).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gazecast/eval/results.hpp"

namespace gazecast::eval {

// `methods`: rows in order (learned variants and baselines present in the results).
std::string MarkdownTable(const std::vector<SettingResult>& settings, const std::vector<std::string>& methods,
                          bool end_pose, bool with_spread);

// The whole report: the run's description, both metrics' tables, the claims.
std::string MarkdownReport(const std::vector<SettingResult>& settings,
                           const std::vector<std::string>& methods, const nlohmann::json& run,
                           const nlohmann::json& claims);

}  // namespace gazecast::eval
