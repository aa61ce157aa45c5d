// The one rule for what the sensors missed: an untracked hand holds its last tracked pose (before its first
// tracked frame, that first one), invalid gaze the last valid point likewise. Flags are kept, so they still
// say what was observed; a hand or gaze never observed is zero.
#pragma once

#include <vector>

#include "gazecast/core/trial.hpp"

namespace gazecast {

void HoldLastTracked(std::vector<Frame>* frames);
std::vector<Frame> HeldLastTracked(std::vector<Frame> frames);
// HeldLastTracked into `held` (not `frames` itself): a vector that had the capacity allocates nothing.
void HoldLastTrackedInto(const std::vector<Frame>& frames, std::vector<Frame>* held);

}  // namespace gazecast
