// The evaluation's plot in the layout of the paper's Figure 4, drawn with OpenCV: one panel per setting
// (columns), end-pose error (top row) and average error (bottom row) against input frames; gaze (linear
// fusion, red) and no gaze (green) with ± one standard deviation over folds, the VQ-VAE floor grey
// dashed, and the two baselines thin (constant velocity blue, minimum-jerk reach orange).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "gazecast/eval/model_evaluation.hpp"
#include "gazecast/eval/results.hpp"

namespace gazecast::tool {

// Writes a PNG; throws std::runtime_error if it cannot be written.
void WriteFigure4(const std::vector<eval::SettingResult>& settings, const std::string& path);

// The same layout for one set of methods measured once (gazecast evaluate): one column titled `title`.
void WriteCurves(const std::map<std::string, eval::Curve>& methods, const std::string& title,
                 const std::string& path);

// The served target's reliability: accuracy against mean predicted probability per bin, the diagonal being
// perfect calibration, bar widths by share of forecasts; ECE in the title.
void WriteReliabilityDiagram(const eval::Calibration& calibration, const std::string& path);

}  // namespace gazecast::tool
