// The paper's claims (issue 5) checked against a run's summaries: with the fewest input frames, gaze's
// end-pose error against no gaze's; whether errors fall from the fewest to the most input frames; at which
// input lengths the learned models beat constant velocity; which fusion is best at each length.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "gazecast/eval/results.hpp"

namespace gazecast::eval {

nlohmann::json CheckClaims(const std::vector<SettingResult>& settings);

}  // namespace gazecast::eval
