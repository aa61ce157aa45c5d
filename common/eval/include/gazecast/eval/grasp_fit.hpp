// The grasp offsets (core/grasp_offsets.hpp) read from trials: for each reaching hand, where its palm is at
// the contact frame relative to its target's centre, in the frame of the reach from its palm at the detected
// onset. Each offset is the per-axis median of its objects' (robust to the odd trial), kept for labels and
// shapes with at least `min_samples` reaches, and for all of them.
#pragma once

#include <string>
#include <vector>

#include "gazecast/core/grasp_offsets.hpp"
#include "gazecast/eval/metrics.hpp"

namespace gazecast::eval {

// `without_label`: leave that label's reaches out, as if its objects had not been seen.
GraspOffsets FitGraspOffsets(const std::vector<TestTrial>& trials, const std::string& without_label = "",
                             int min_samples = 8);

}  // namespace gazecast::eval
