// Where the server's causal reach tracker finds each onset, against the offline onset (OfflineOnset) of a
// reference recording of the same trial: the trial as recorded, when the trials measured are that recording
// with a sensor degraded; else the trial itself. A reach found early forecasts from frames at rest; one
// found late, or not at all, forecasts late or never.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gazecast/core/reach_tracker.hpp"
#include "gazecast/core/trial.hpp"

namespace gazecast::eval {

// A detected onset more than `early` frames before the reference's is early, more than `late` frames after
// it late (the tracker is causal, so it is a few frames after). The counts are frames at `frame_rate` and
// cover the same time at a trial's own rate.
struct OnsetTolerance {
  int early = 4, late = 6;
  double frame_rate = 30;  // Hz
};

struct OnsetAgreement {
  int trials = 0, early = 0, on_time = 0, late = 0;
  int not_found = 0;              // no reach found before contact
  double mean_offset_frames = 0;  // detected − reference in frames at the tolerance's rate, over those found
};

// Empty when `reference` can be a recording of the same trial as `trial` (subject, motion, contact frame,
// frame count, rate and the first and last time stamps), else what differs.
std::string ReferenceMismatch(const Trial& trial, const Trial& reference);

// `references[i]` is the reference recording of `trials[i]`; throws std::invalid_argument naming the first
// pair that differs (ReferenceMismatch) or when the counts differ.
OnsetAgreement MeasureOnsets(const std::vector<Trial>& trials, const std::vector<Trial>& references,
                             const OnsetConfig& config, const OnsetTolerance& tolerance = {});

// {"trials", "early", "on_time", "late", "not_found", "mean_offset_frames"}
nlohmann::json ToJson(const OnsetAgreement& a);

}  // namespace gazecast::eval
