#include "gazecast/train/training_data.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "gazecast/core/reach_tracker.hpp"
#include "gazecast/core/trial_window.hpp"
#include "gazecast/model/features.hpp"

namespace gazecast::train {

using namespace model;

double CommonFrameRate(const std::vector<Trial>& trials) {
  if (trials.empty()) throw std::invalid_argument("no trials to take a frame rate from");
  const Trial& first = trials.front();
  for (const Trial& t : trials)
    if (!SameFrameRate(t.frame_rate, first.frame_rate))
      throw std::invalid_argument("training trials must share one frame rate: " + t.subject + " " + t.motion +
                                  " is at " + std::to_string(t.frame_rate) + " Hz, " + first.subject + " " +
                                  first.motion + " at " + std::to_string(first.frame_rate) + " Hz");
  return first.frame_rate;
}

std::vector<PreparedTrial> PrepareTrials(const std::vector<Trial>& trials, const OnsetConfig& onset,
                                         int* left_out) {
  std::vector<PreparedTrial> out;
  int missing = 0;
  for (const auto& t : trials) {
    const int o = DetectedOnset(t, onset);
    if (o < 0) {
      ++missing;
      continue;
    }
    out.push_back({t, o});
  }
  if (left_out) *left_out = missing;
  return out;
}

PoseWindow RandomPoseWindow(const ForecastModel& m, const Trial& trial, int window, Rng& rng) {
  const int n = static_cast<int>(trial.frames.size());
  const int start = n > window ? rng.Int(0, n - window) : 0;
  const PredictorInput input = TrialWindow(trial, start, window);
  const CanonicalWindow w = MakeCanonicalWindow(input.frames, input.objects);
  return {PoseFeatures(m.normalizer, w, 0, window), PoseTargets(m.normalizer, w, 0, window)};
}

TokenSequence Tokenise(const ForecastModel& m, const Trial& trial, int start) {
  if (start > trial.contact_frame) return {};
  const int codes = (trial.contact_frame - start) / kFramesPerCode + 1;
  const PredictorInput input = TrialWindow(trial, start, codes * kFramesPerCode);
  const CanonicalWindow w = MakeCanonicalWindow(input.frames, input.objects);
  TokenSequence s;
  s.codes = m.vqvae->Encode(PoseFeatures(m.normalizer, w, 0, codes * kFramesPerCode));
  s.gaze = GazeFeatures(m.normalizer, w, 0, codes);
  s.objects = ObjectFeatures(m.normalizer, w);
  return s;
}

std::vector<CanonicalWindow> NormalisationWindows(const std::vector<PreparedTrial>& trials, int lead_frames) {
  std::vector<CanonicalWindow> windows;
  for (const auto& p : trials) {
    const int start = p.onset - lead_frames;
    const PredictorInput input = TrialWindow(p.trial, start, static_cast<int>(p.trial.frames.size()) - start);
    windows.push_back(MakeCanonicalWindow(input.frames, input.objects));
  }
  return windows;
}

}  // namespace gazecast::train
