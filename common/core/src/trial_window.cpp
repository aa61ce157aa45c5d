#include "gazecast/core/trial_window.hpp"

#include <algorithm>

#include "gazecast/core/held_frames.hpp"

namespace gazecast {

PredictorInput TrialWindow(const Trial& trial, int start, int count) {
  PredictorInput input;
  input.frame_rate = trial.frame_rate;
  input.objects = trial.objects;
  const int last = static_cast<int>(trial.frames.size()) - 1;
  for (int i = 0; i < count; ++i) {
    Frame f = trial.frames[std::clamp(start + i, 0, last)];
    f.t = (start + i) / trial.frame_rate;
    input.frames.push_back(f);
  }
  HoldLastTracked(&input.frames);
  return input;
}

}  // namespace gazecast
