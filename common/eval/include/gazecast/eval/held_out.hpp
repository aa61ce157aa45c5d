// Held-out numbers the model file and `gazecast train` report: the VQ-VAE's reconstruction palm error and
// the forecast's end-pose and average palm errors at given input lengths (DESIGN.md's metrics). The input
// window starts `lead_frames` before the detected onset (the first frame held if the trial starts later);
// a trial counts at input length N when frame start + N − 1 comes before contact.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <vector>

#include "gazecast/model/forecast_model.hpp"
#include "gazecast/predict/predictor.hpp"

namespace gazecast::eval {

struct InputLengthMetrics {
  int trials = 0;
  double end_pose_error = 0;  // m, palm distance at the ground-truth final frame, mean of both hands
  double average_error = 0;   // m, over the ground-truth horizon
};

struct HeldOutMetrics {
  int trials = 0;
  double recon_palm_error = 0;  // m, whole trials, both hands
  std::map<int, InputLengthMetrics> learned, constant_velocity;
};

HeldOutMetrics EvaluateHeldOut(const model::ForecastModel& model, const std::vector<Trial>& trials,
                               const std::vector<int>& input_frames);
// The same for any predictor (the model supplies the window's lead).
InputLengthMetrics EvaluatePredictor(const Predictor& predictor, const std::vector<Trial>& trials,
                                     int input_frames, int lead_frames);
// The predictor input of `count` frames from `start` (frames before the first held at the first).
PredictorInput WindowInput(const Trial& trial, int start, int count);

nlohmann::json ToJson(const HeldOutMetrics& m);

}  // namespace gazecast::eval
