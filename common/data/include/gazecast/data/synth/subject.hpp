// A synthetic subject: the per-person traits that stay fixed across that person's trials.
#pragma once

#include <string>

#include "gazecast/data/synth/hand_model.hpp"

namespace gazecast::synth {

// How a subject reaches and looks, by style (docs/synthetic-data.md gives each range and its source):
// reference, the ranges the generator had first (straight paths, early velocity peaks, gaze before the hand,
// hands resting on the table); varied, the wider variation the literature also reports.
enum class Style { kReference, kVaried };
const char* ToString(Style style);  // "reference", "varied"

struct Habits {
  double path_bow = 0.015;   // m, sideways bow of the path (sign per trial), as a standard deviation
  bool bow_is_scale = true;  // reference: bow ~ N(0, path_bow); varied: |bow| around path_bow
  double skew_min = 0.2, skew_max = 0.4;  // velocity peak placement (ReachProgress)
  double lift_scale = 1.0;
  double late_gaze_chance = 0.0;  // the hand sets off before gaze reaches its target
  double distractor_glance_chance = 0.3;
  double blinks_per_second = 0.3;
  double rest_back = 0.0, rest_raise = 0.0;  // m, wrists behind the table edge and above the table at rest
  double table_shift = 0.0;                  // m, how far the objects' area may move from the reference one
};

struct Subject {
  std::string id;  // "S01".."S15"
  Style style = Style::kReference;
  Habits habits;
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

Subject MakeSubject(int index, uint64_t seed, Style style = Style::kReference);

}  // namespace gazecast::synth
