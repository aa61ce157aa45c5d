#include "gazecast/data/synth/subject.hpp"

#include <algorithm>
#include <cstdio>

#include "gazecast/core/rng.hpp"

namespace gazecast::synth {

Subject MakeSubject(int index, uint64_t seed) {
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
  return s;
}

}  // namespace gazecast::synth
