// What training draws from: trials with the reach onset the server's tracker finds in them (ReachTracker),
// and the two kinds of samples, cut and tokenised by the model's one input pipeline (model/features.hpp).
#pragma once

#include <vector>

#include "gazecast/core/rng.hpp"
#include "gazecast/core/trial.hpp"
#include "gazecast/model/forecast_model.hpp"

namespace gazecast::train {

struct PreparedTrial {
  Trial trial;
  int onset = -1;  // DetectedOnset with the model's onset settings
};
// The one frame rate of `trials`, the rate networks trained on them learn frames at; throws
// std::invalid_argument for trials at rates more than SameFrameRate apart, or none.
double CommonFrameRate(const std::vector<Trial>& trials);

// Trials whose reach the tracker finds before contact; the others are counted in `left_out` (may be null).
std::vector<PreparedTrial> PrepareTrials(const std::vector<Trial>& trials, const OnsetConfig& onset,
                                         int* left_out = nullptr);

// A VQ-VAE sample: `window` frames from a random start, as encoder input and reconstruction target.
struct PoseWindow {
  model::Mat<float> input, target;
};
PoseWindow RandomPoseWindow(const model::ForecastModel& m, const Trial& trial, int window, Rng& rng);

// A generator sequence: the codes s_1..s_T of the frames [start, start + 4T) of the trial, the code holding
// the contact frame last, with their gaze features and the scene, as the server's tokeniser makes them for a
// window that starts at `start`.
struct TokenSequence {
  std::vector<int> codes;
  model::Mat<float> gaze;     // (T × kGazeFeatureDims)
  model::Mat<float> objects;  // (m × kObjectFeatureDims)
};
TokenSequence Tokenise(const model::ForecastModel& m, const Trial& trial, int start);

// Canonical windows of the trials from `lead_frames` before their onset, to fit the normaliser on.
std::vector<model::CanonicalWindow> NormalisationWindows(const std::vector<PreparedTrial>& trials,
                                                         int lead_frames);

}  // namespace gazecast::train
