// A window of a recorded trial as the server would have it: `count` frames from `start`, stamped at their
// place in the trial, frames before the first or after the last holding that frame, untracked hands and
// invalid gaze holding their last observed values within the window (HoldLastTracked), the trial's scene.
#pragma once

#include "gazecast/core/forecast.hpp"

namespace gazecast {

PredictorInput TrialWindow(const Trial& trial, int start, int count);

}  // namespace gazecast
