// Training-time variation for what a real population and real sensors bring that the training trials may
// lack. Each transform is applied to a whole trial (docs/model.md lists the ranges and why):
//   hand size        each hand's joints scaled about its wrist by 1 ± 15 %
//   time warp        the trial replayed 25 % slower to 25 % faster (joints and gaze interpolated)
//   mirror           half the trials reflected left for right (x → −x, the hands swapped)
//   gaze noise       a per-trial offset of 1–3° and per-frame jitter of 0.3°, at the gaze point's distance
//   gaze latency     gaze delayed by 0–150 ms
//   gaze dropout     blinks (3–5 frames, 0.3 a second) and, in one trial of ten, a loss of 10–20 frames
//   tracking dropout hands lost for 1–4 frames (1 % of frames start a loss), now and then for 5–12
//   key point noise  object key points moved by 1 cm (per object) and 0.5 cm (per point); joints by 1 mm
#pragma once

#include <nlohmann/json.hpp>

#include "gazecast/core/rng.hpp"
#include "gazecast/core/trial.hpp"

namespace gazecast::train {

struct AugmentOptions {
  bool hand_size = true;
  bool time_warp = true;
  bool mirror = true;
  bool gaze_noise = true;
  bool gaze_latency = true;
  bool gaze_dropout = true;
  bool tracking_dropout = true;
  bool keypoint_noise = true;

  void SetAll(bool on);
  bool Any() const;
};
nlohmann::json ToJson(const AugmentOptions& o);

// A varied copy of `trial`; the same trial and random state give the same copy.
Trial Augment(const Trial& trial, const AugmentOptions& options, Rng& rng);

// The transforms one by one, for tests and for the flags.
void ScaleHands(Trial* trial, double left_scale, double right_scale);
Trial TimeWarp(const Trial& trial, double speed);  // speed > 1: faster
void Mirror(Trial* trial);

}  // namespace gazecast::train
