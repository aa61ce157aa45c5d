// What the gaze of an input window can tell: per input length, the fraction of the trials that count
// whose last valid gaze point of the window is nearest (of the scene's objects) to one of the trial's
// targets. Gaze that has not reached the target cannot help a forecast, so this bounds what fusion can do.
#pragma once

#include <map>
#include <vector>

#include "gazecast/eval/metrics.hpp"

namespace gazecast::eval {

std::map<int, double> GazeOnTargetFraction(const std::vector<TestTrial>& trials,
                                           const std::vector<int>& input_frames, int lead_frames);

}  // namespace gazecast::eval
