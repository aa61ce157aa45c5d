// A synthetic subject: the per-person traits that stay fixed across that person's trials.
#pragma once

#include <string>

#include "gazecast/data/synth/hand_model.hpp"

namespace gazecast::synth {

struct Subject {
  std::string id;  // "S01".."S15"
  Side dominant = Side::kRight;
  HandBones bones;
  double peak_speed = 0.9;         // m/s, the subject's typical peak wrist speed
  double eye_hand_latency = 0.15;  // s, gaze arrival on the target to hand movement onset
  double tracker_error_deg = 2.5;  // systematic eye-tracker error
  double fixation_jitter_deg = 0.3;
  double joint_jitter = 0.0015;  // m, per-joint tracker noise
  double hand_jitter = 0.002;    // m, whole-hand tracker noise
  Eigen::Vector3d eye = {0.0, -0.12, 0.45};
};

Subject MakeSubject(int index, uint64_t seed);

}  // namespace gazecast::synth
