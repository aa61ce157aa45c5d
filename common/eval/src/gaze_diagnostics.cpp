#include "gazecast/eval/gaze_diagnostics.hpp"

#include <algorithm>
#include <cmath>

namespace gazecast::eval {

std::map<int, double> GazeOnTargetFraction(const std::vector<TestTrial>& trials,
                                           const std::vector<int>& input_frames, int lead_frames) {
  std::map<int, double> out;
  for (int n : input_frames) {
    int counted = 0, on_target = 0;
    for (const auto& t : trials) {
      if (!Counts(t, n, lead_frames)) continue;
      ++counted;
      const auto& frames = t.trial->frames;
      const int last = std::min(t.onset - lead_frames + n - 1, static_cast<int>(frames.size()) - 1);
      const Frame* gazed = nullptr;
      for (int i = std::max(0, t.onset - lead_frames); i <= last; ++i)
        if (frames[i].gaze_valid) gazed = &frames[i];
      if (!gazed || t.trial->objects.empty()) continue;
      int nearest = -1;
      double d = INFINITY;
      for (const auto& o : t.trial->objects)
        if (o.DistanceTo(gazed->gaze) < d) d = o.DistanceTo(gazed->gaze), nearest = o.id;
      if (NamesATarget(t, nearest)) ++on_target;
    }
    if (counted > 0) out[n] = static_cast<double>(on_target) / counted;  // lengths no trial counts at: absent
  }
  return out;
}

}  // namespace gazecast::eval
