// How the onsets the server's causal tracker finds on some trials agree with the offline onset
// (OfflineOnset) of reference recordings of the same trials: the recordings as made, when the trials are
// those recordings with a sensor degraded, or the trials themselves. A reach started early forecasts from
// frames of rest; one started late or not at all forecasts late or never.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "gazecast/core/reach_tracker.hpp"
#include "gazecast/core/trial.hpp"

namespace gazecast::eval {

// Frame counts at 30 Hz, scaled to each trial's rate: a detected onset more than `early` frames before the
// reference is early, more than `late` after it late (the tracker is causal, so it is a few frames after).
struct OnsetTolerance {
  int early = 4, late = 6;
};

struct OnsetAgreement {
  int trials = 0, early = 0, on_time = 0, late = 0;
  int not_found = 0;              // no reach found before contact
  double mean_offset_frames = 0;  // detected − reference, over the trials with a reach found
};

// `references[i]` is the reference recording of `trials[i]`; they must have as many frames at the same rate.
OnsetAgreement MeasureOnsets(const std::vector<Trial>& trials, const std::vector<Trial>& references,
                             const OnsetConfig& config, const OnsetTolerance& tolerance = {});

// {"trials", "early", "on_time", "late", "not_found", "mean_offset_frames"}
nlohmann::json ToJson(const OnsetAgreement& a);

}  // namespace gazecast::eval
