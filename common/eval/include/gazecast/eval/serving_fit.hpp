// Fits what the served forecast needs beyond the networks (model/serving.hpp) on validation trials, never on
// test trials: every window that starts at the detected onset, of 8, 10, … 44 frames, ending before contact.
// - The grasp offsets of the timed reach (eval/grasp_fit.hpp), from the reaches of the validation trials and
//   of `training` (the networks' own trials may feed them: they are per-label medians, which no network
//   learns, and with more reaches a label stays known once a validation subject's own are left out).
// - The out-of-distribution threshold: a quantile of the windows' input reconstruction errors.
// - Per cell (input length bucket × gaze agreement × out of distribution × gazed label known to the grasp
//   offsets), the convex weights of the forecasts, on a grid over the simplex, that give the lowest mean of
//   end-pose and average error; then near-frame and far-frame weights apart from them where a ramp between
//   the two lowers it further. A window with a gazed object is fitted twice: for the unknown-label cells
//   with its timed reach to offsets fitted without its object's label (as an object never seen), for the
//   known-label cells with offsets fitted without its subject's reaches (as a new person reaching for a
//   known object). The out-of-distribution cells may weigh only the forecasts without a network in them:
//   constant velocity, the reach to the centre and the timed reach. Every window is
//   also fitted once with its gaze removed, for the cells without gaze. A cell with too few windows takes
//   the weights of its length bucket's windows of the same gaze state, else of those of the nearest buckets
//   as well (taken until there are enough), or else (a known-label cell) its unknown-label cell's, or else
//   the rule for its gaze state.
// - The target calibration: logistic regression of "the named target is one of the trial's targets" on
//   model::CalibrationFeatures of the blended forecasts.
#pragma once

#include <vector>

#include "gazecast/core/progress.hpp"
#include "gazecast/core/trial.hpp"
#include "gazecast/model/forecast_model.hpp"

namespace gazecast::eval {

struct ServingFitOptions {
  std::vector<int> input_frames = {8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30, 32, 34, 36, 38, 40, 42, 44};
  double weight_step = 0.1;                   // the grid, then refined down to an eighth of it
  std::vector<int> ramp_frames = {4, 8, 16};  // the near-to-far ramps tried (model::BlendSchedule)
  int min_cell_windows = 30;
  double ood_quantile = 0.99;
};

// Returns the model's serving parameters fitted on `validation`, the grasp offsets on `training`'s reaches
// too (the model's own are ignored).
model::ServingParams FitServing(const model::ForecastModel& model, const std::vector<Trial>& validation,
                                const ServingFitOptions& options = {},
                                const std::vector<Trial>& training = {});

}  // namespace gazecast::eval
