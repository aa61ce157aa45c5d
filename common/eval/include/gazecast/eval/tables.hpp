// The evaluation's Markdown: for the end-pose and the average error, a table in the layout of the paper's
// Table II (setting × method rows, input-frame columns; the lowest gaze-fusion error of a column in bold)
// of the means over folds, and the same table with the spread (± standard deviation over folds, folds).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gazecast/eval/results.hpp"

namespace gazecast::eval {

enum class Metric { kEndPose, kAverage, kTargetCorrect };

// `methods`: rows in order (learned variants and baselines present in the results). Bold: the best gaze
// fusion of a column (lowest error, highest target fraction).
std::string MarkdownTable(const std::vector<SettingResult>& settings, const std::vector<std::string>& methods,
                          Metric metric, bool with_spread);

// The whole report: the run's description, both metrics' tables, the claims.
std::string MarkdownReport(const std::vector<SettingResult>& settings,
                           const std::vector<std::string>& methods, const nlohmann::json& run,
                           const nlohmann::json& claims);

}  // namespace gazecast::eval
