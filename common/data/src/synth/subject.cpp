#include "gazecast/data/synth/subject.hpp"

#include <algorithm>
#include <cstdio>

#include "gazecast/core/rng.hpp"

namespace gazecast::synth {

const char* ToString(Style style) {
  return style == Style::kReference ? "reference" : "varied";
}

namespace {

// The varied style's ranges, drawn per subject (docs/synthetic-data.md).
Habits VariedHabits(Rng& rng) {
  Habits h;
  h.path_bow = rng.Uniform(0.04, 0.10);  // curved paths
  h.bow_is_scale = false;
  const double peak = rng.Uniform(-0.15, 0.15);  // velocity peak from 46 % to 54 % of the reach
  h.skew_min = peak - 0.05, h.skew_max = peak + 0.05;
  h.lift_scale = rng.Uniform(1.0, 1.6);
  h.late_gaze_chance = rng.Uniform(0.3, 0.7);
  h.distractor_glance_chance = rng.Uniform(0.4, 0.8);
  h.blinks_per_second = rng.Uniform(0.3, 0.6);
  h.rest_back = rng.Uniform(0.0, 0.12);
  h.rest_raise = rng.Uniform(0.02, 0.12);
  h.table_shift = 0.12;
  return h;
}

}  // namespace

Subject MakeSubject(int index, uint64_t seed, Style style) {
  Rng rng = Rng::Stream(seed, 1000 + static_cast<uint64_t>(index));
  Subject s;
  char id[16];
  std::snprintf(id, sizeof(id), "S%02d", index + 1);
  s.id = id;
  s.dominant = rng.Chance(0.12) ? Side::kLeft : Side::kRight;
  // Adult hand lengths span about 0.17 m (small female) to 0.20 m (large male).
  s.bones = HandBones::FromHandLength(std::clamp(rng.Normal(0.185, 0.009), 0.17, 0.20));
  s.peak_speed = rng.Uniform(0.72, 1.05);
  s.eye_hand_latency = rng.Uniform(0.08, 0.25);
  s.tracker_error_deg = rng.Uniform(2.0, 3.0);
  s.fixation_jitter_deg = rng.Uniform(0.1, 0.5);
  s.joint_jitter = rng.Uniform(0.001, 0.002);
  s.hand_jitter = rng.Uniform(0.0015, 0.003);
  s.eye = {rng.Normal(0.0, 0.02), rng.Uniform(-0.16, -0.08), rng.Uniform(0.40, 0.50)};
  s.style = style;
  if (style == Style::kVaried) {
    Rng habits =
        Rng::Stream(seed, 2000 + static_cast<uint64_t>(index));  // the reference draws stay as they were
    s.habits = VariedHabits(habits);
  }
  return s;
}

}  // namespace gazecast::synth
