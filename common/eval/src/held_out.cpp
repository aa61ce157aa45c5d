#include "gazecast/eval/held_out.hpp"

#include <algorithm>

#include "gazecast/predict/constant_velocity.hpp"
#include "gazecast/predict/learned_predictor.hpp"

namespace gazecast::eval {

using namespace model;

PredictorInput WindowInput(const Trial& trial, int start, int count) {
  PredictorInput input;
  input.frame_rate = trial.frame_rate;
  input.objects = trial.objects;
  const int last = static_cast<int>(trial.frames.size()) - 1;
  for (int i = 0; i < count; ++i) {
    Frame f = trial.frames[std::clamp(start + i, 0, last)];
    f.t = (start + i) / trial.frame_rate;
    input.frames.push_back(f);
  }
  return input;
}

InputLengthMetrics EvaluatePredictor(const Predictor& predictor, const std::vector<Trial>& trials,
                                     int input_frames, int lead_frames) {
  InputLengthMetrics m;
  for (const auto& trial : trials) {
    const int start = DetectedOnsetFrame(trial) - lead_frames;
    const int first_future = start + input_frames;
    if (first_future > trial.contact_frame) continue;
    const Forecast f = predictor.Predict(WindowInput(trial, start, input_frames));
    const FrameArrays truth = PrepareFrames(trial.frames);
    const int horizon = trial.contact_frame - first_future + 1;
    const int last = static_cast<int>(truth.poses.rows()) - 1;
    double sum = 0;
    for (int k = 0; k < horizon; ++k) {
      const Pose& predicted = f.frames[std::min<size_t>(k, f.frames.size() - 1)];
      // A window that starts before the trial holds its first frame (WindowInput); so does the truth.
      sum += PalmError(predicted, truth.poses.row(std::clamp(first_future + k, 0, last)).transpose());
    }
    const Pose& end = f.frames[std::min<size_t>(horizon - 1, f.frames.size() - 1)];
    m.end_pose_error += PalmError(end, truth.poses.row(trial.contact_frame).transpose());
    m.average_error += sum / horizon;
    ++m.trials;
  }
  if (m.trials > 0) m.end_pose_error /= m.trials, m.average_error /= m.trials;
  return m;
}

HeldOutMetrics EvaluateHeldOut(const ForecastModel& model, const std::vector<Trial>& trials,
                               const std::vector<int>& input_frames) {
  HeldOutMetrics m;
  m.trials = static_cast<int>(trials.size());
  double frames = 0;
  for (const auto& t : trials) {
    const FrameArrays a = PrepareFrames(t.frames);
    const int n = static_cast<int>(a.poses.rows()) / kFramesPerCode * kFramesPerCode;
    const auto codes = model.vqvae->Encode(model.normalizer.Poses(a.poses.topRows(n)));
    const Eigen::MatrixXd recon = model.normalizer.Denormalise(model.vqvae->Decode(codes));
    for (int i = 0; i < n; ++i)
      m.recon_palm_error += PalmError(recon.row(i).transpose(), a.poses.row(i).transpose());
    frames += n;
  }
  if (frames > 0) m.recon_palm_error /= frames;
  // The predictor shares the model without owning it.
  const LearnedPredictor learned(std::shared_ptr<const ForecastModel>(&model, [](const ForecastModel*) {}));
  const ConstantVelocityPredictor cv(model.max_horizon_frames);
  for (int n : input_frames) {
    m.learned[n] = EvaluatePredictor(learned, trials, n, model.lead_frames);
    m.constant_velocity[n] = EvaluatePredictor(cv, trials, n, model.lead_frames);
  }
  return m;
}

nlohmann::json ToJson(const HeldOutMetrics& m) {
  nlohmann::json j = {{"trials", m.trials}, {"vqvae_recon_palm_error_m", m.recon_palm_error}};
  auto rows = [](const std::map<int, InputLengthMetrics>& by_length) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [n, v] : by_length)
      out[std::to_string(n)] = {
          {"trials", v.trials}, {"end_pose_error_m", v.end_pose_error}, {"average_error_m", v.average_error}};
    return out;
  };
  j["learned"] = rows(m.learned);
  j["constant_velocity"] = rows(m.constant_velocity);
  return j;
}

}  // namespace gazecast::eval
