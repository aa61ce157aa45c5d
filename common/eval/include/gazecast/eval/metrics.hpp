// DESIGN.md's metrics on the evaluation's input windows. An input of N frames starts `lead` frames before
// the motion onset the server's tracker finds (DetectedOnset; lead 0 counts as the server does; frames
// before the trial's first hold the first) and a trial counts at N when its first predicted frame,
// start + N, is not after contact. A trial in which the tracker finds no reach before contact counts nowhere
// (the server would not forecast it).
// The forecast is compared with the ground truth over the horizon first predicted frame … contact frame; a
// forecast shorter than that holds its last frame. Palm = mean of joints 0, 5, 9, 13, 17; the error of a
// frame is the palm distance averaged over both hands (untracked ground truth holds its last tracked
// values). End-pose error: at the contact frame. Average error: mean over the horizon.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "gazecast/core/reach_tracker.hpp"
#include "gazecast/eval/results.hpp"
#include "gazecast/model/forecast_model.hpp"
#include "gazecast/predict/predictor.hpp"

namespace gazecast::eval {

// A test trial with what every method's scoring needs, computed once.
struct TestTrial {
  const Trial* trial = nullptr;
  std::vector<Frame> truth;  // the trial's frames, untracked hands holding their last tracked pose
  int onset = 0;
};
// The trial prepared for evaluation, if a reach is detected in it.
std::optional<TestTrial> PrepareTestTrial(const Trial& trial, const OnsetConfig& onset);
// The trials with a detected reach; `without_reach` (may be null) counts the others.
std::vector<TestTrial> PrepareTestTrials(const std::vector<Trial>& trials, const OnsetConfig& onset,
                                         int* without_reach = nullptr);

bool NamesATarget(const TestTrial& t, int object_id);  // is the object one of the trial's targets

// The first predicted frame of an N-frame input, and whether the trial counts at N.
int FirstFutureFrame(const TestTrial& t, int input_frames, int lead_frames);
bool Counts(const TestTrial& t, int input_frames, int lead_frames);

// End-pose and average error of `predicted` (frames after the input, oldest first; at least one).
LengthErrors ScoreForecast(const TestTrial& t, int first_future, const std::vector<Pose>& predicted);

// One forecast's named target: its probability and whether it is one of the trial's targets.
struct TargetCall {
  int input_frames = 0;
  double probability = 0;
  bool correct = false;
};

// Mean errors of a predictor over the trials that count, per input length; `calls` (may be null) gets every
// forecast's named target.
Curve EvaluateCurve(const Predictor& predictor, const std::vector<TestTrial>& trials,
                    const std::vector<int>& input_frames, int lead_frames,
                    std::vector<TargetCall>* calls = nullptr);

// The curves of several forecasts made together from each window (a blend's parts from one pass of its
// networks): `forecasts` returns `count` of them, each scored into the curve of its place; `calls` gets the
// first one's named targets.
using ForecastsOfWindow = std::function<std::vector<Forecast>(const PredictorInput&)>;
std::vector<Curve> EvaluateCurves(const ForecastsOfWindow& forecasts, size_t count,
                                  const std::vector<TestTrial>& trials, const std::vector<int>& input_frames,
                                  int lead_frames, std::vector<TargetCall>* calls = nullptr);

// The VQ-VAE reconstruction floor: every trial encoded and decoded whole (its first 4·⌊n/4⌋ frames, the
// rest holding the last decoded frame), scored on the same windows as the forecasts.
Curve ReconstructionFloor(const model::ForecastModel& model, const std::vector<TestTrial>& trials,
                          const std::vector<int>& input_frames, int lead_frames);

}  // namespace gazecast::eval
