// Eye gaze as an eye tracker reports it: fixations joined by short saccades, a systematic angular error of
// 2-3 degrees, fixational jitter of 0.1-0.5 degrees, depth error along the line of sight, and blinks.
#pragma once

#include <vector>

#include "gazecast/core/rng.hpp"
#include "gazecast/core/trial.hpp"
#include "gazecast/data/synth/subject.hpp"

namespace gazecast::synth {

struct Fixation {
  double start = 0.0;  // s, when the saccade to this fixation begins
  Eigen::Vector3d point;
};

constexpr double kSaccadeDuration = 0.05;  // s

// Fills frames[i].gaze and gaze_valid from a scan path sorted by start time.
void RenderGaze(const std::vector<Fixation>& scan_path, const Subject& subject, Rng& rng,
                std::vector<Frame>* frames);

}  // namespace gazecast::synth
