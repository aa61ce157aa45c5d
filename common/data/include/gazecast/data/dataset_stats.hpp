// The summary `gazecast stats` prints: counts and the kinematic measures DESIGN.md's data facts are about,
// measured from the trial files alone (no generator internals).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gazecast/core/trial.hpp"

namespace gazecast {

// Measures of one reaching hand in one trial.
struct ReachMeasures {
  double duration = 0.0;                 // s, motion onset to contact
  double peak_wrist_speed = 0.0;         // m/s
  double aperture_peak_fraction = -1.0;  // when the grip is widest, as a fraction of the reach (-1: n/a)
  // s from the first gaze sample on this hand's target (within kGazeLookback before onset) to onset;
  // -1 if the hand set off toward a target it had not looked at.
  double gaze_to_onset = -1.0;
  double gaze_after_onset = -1.0;  // for those: s from onset until gaze first lands on the target (-1: never)
  double peak_fraction = 0.0;      // when the wrist is fastest, as a fraction of the reach
  double path_bow = 0.0;           // m, the wrist path's largest horizontal distance from its chord
  double rest_height = 0.0;        // m, wrist height above the table at onset
};

struct TrialMeasures {
  std::vector<ReachMeasures> reaches;  // one per hand the motion uses
  double gaze_lead = -1.0;             // s before contact that gaze settles on a target (-1: never)
  double bone_length_spread = 0.0;     // m, RMS over bones of each bone's within-trial standard deviation
};

TrialMeasures MeasureTrial(const Trial& trial);

struct Range {
  double median = 0.0, min = 0.0, max = 0.0;
  size_t count = 0;
};
Range Summarise(std::vector<double> values);

struct DatasetSummary {
  size_t trials = 0;
  size_t subjects = 0;
  size_t frames = 0;
  std::map<std::string, size_t> trials_per_motion;
  std::map<std::string, size_t> trials_per_hands;
  std::map<std::string, size_t> trials_per_source;
  Range reach_duration, peak_wrist_speed, gaze_lead, gaze_to_onset, gaze_after_onset, bone_length_spread,
      aperture_peak_fraction, peak_fraction, path_bow, rest_height;
  size_t reaches_without_gaze = 0;  // reaches whose target gaze had not visited before onset
  double tracked_fraction = 0.0, gaze_valid_fraction = 0.0;
};

DatasetSummary SummariseDataset(const std::vector<Trial>& trials);
nlohmann::json SummaryToJson(const DatasetSummary& summary);

// Gaze counts as on a target within this distance of its shape (SceneObject::DistanceTo).
constexpr double kGazeOnTargetRadius = 0.08;
constexpr double kGazeLookback = 1.5;  // s

}  // namespace gazecast
