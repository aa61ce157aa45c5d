#include "gazecast/eval/model_evaluation.hpp"

#include <algorithm>
#include <cmath>

#include "gazecast/core/trial_window.hpp"
#include "gazecast/model/features.hpp"
#include "gazecast/predict/frame_rate.hpp"
#include "gazecast/predict/served_predictor.hpp"

namespace gazecast::eval {

namespace {

constexpr int kReliabilityBins = 10;

CalibrationAt Summary(const std::vector<const TargetCall*>& calls) {
  CalibrationAt c;
  c.forecasts = static_cast<int>(calls.size());
  if (calls.empty()) return c;
  double bins_correct[kReliabilityBins] = {}, bins_probability[kReliabilityBins] = {};
  int bins_count[kReliabilityBins] = {};
  for (const TargetCall* call : calls) {
    const int b = std::min(kReliabilityBins - 1, static_cast<int>(call->probability * kReliabilityBins));
    bins_correct[b] += call->correct, bins_probability[b] += call->probability, ++bins_count[b];
    c.accuracy += call->correct, c.mean_probability += call->probability;
  }
  c.accuracy /= calls.size(), c.mean_probability /= calls.size();
  for (int b = 0; b < kReliabilityBins; ++b)
    if (bins_count[b] > 0)
      c.expected_calibration_error +=
          std::abs(bins_correct[b] - bins_probability[b]) / static_cast<double>(calls.size());
  return c;
}

double ReconstructionError(const model::ForecastModel& m, const std::vector<TestTrial>& trials) {
  double sum = 0;
  long count = 0;
  for (const TestTrial& t : trials) {
    int n = (static_cast<int>(t.truth.size()) - t.onset) / model::kFramesPerCode * model::kFramesPerCode;
    if (n == 0) continue;
    PredictorInput window = TrialWindow(*t.trial, t.onset, n);
    if (!SameFrameRate(window.frame_rate, m.frame_rate)) {  // the frames the networks would see
      PredictorInput native;
      ResampleInputInto(window, m.frame_rate, &native);
      window = std::move(native);
      n = static_cast<int>(window.frames.size()) / model::kFramesPerCode * model::kFramesPerCode;
      if (n == 0) continue;
    }
    const model::CanonicalWindow w = model::MakeCanonicalWindow(window.frames, window.objects);
    const Eigen::MatrixXd recon = m.normalizer.Denormalise(
        m.vqvae->Decode(m.vqvae->Encode(model::PoseFeatures(m.normalizer, w, 0, n))));
    for (int r = 0; r < n; ++r)
      sum += PalmError(recon.row(r).transpose(), w.poses.row(r).transpose()), ++count;
  }
  return count > 0 ? sum / count : 0.0;
}

nlohmann::json ToJson(const CalibrationAt& c) {
  return {{"forecasts", c.forecasts},
          {"accuracy", c.accuracy},
          {"mean_probability", c.mean_probability},
          {"expected_calibration_error", c.expected_calibration_error}};
}

}  // namespace

Calibration MeasureCalibration(const std::vector<TargetCall>& calls) {
  Calibration out;
  std::vector<const TargetCall*> all;
  std::map<int, std::vector<const TargetCall*>> by_length;
  out.bins.assign(kReliabilityBins, {});
  for (const TargetCall& c : calls) {
    all.push_back(&c);
    by_length[c.input_frames].push_back(&c);
    ReliabilityBin& b =
        out.bins[std::min(kReliabilityBins - 1, static_cast<int>(c.probability * kReliabilityBins))];
    ++b.forecasts, b.mean_probability += c.probability, b.accuracy += c.correct;
  }
  for (ReliabilityBin& b : out.bins)
    if (b.forecasts > 0) b.mean_probability /= b.forecasts, b.accuracy /= b.forecasts;
  out.all = Summary(all);
  for (const auto& [n, list] : by_length) out.by_length[n] = Summary(list);
  return out;
}

std::map<std::string, Curve> EvaluateServedParts(const ServedPredictor& served,
                                                 const std::vector<TestTrial>& trials,
                                                 const std::vector<int>& input_frames, int lead_frames) {
  const std::vector<model::Component> shown = {model::Component::kTimedReach, model::Component::kGoalReach,
                                               model::Component::kLearnedReach};
  const double native_rate = served.Model().frame_rate;
  const auto parts_alone = [&](const PredictorInput& input) {
    const bool resampled = !SameFrameRate(input.frame_rate, native_rate);
    PredictorInput native;
    if (resampled) ResampleInputInto(input, native_rate, &native);
    ServedParts parts = served.Parts(resampled ? native : input);
    std::vector<Forecast> out;
    for (model::Component part : shown) {
      Forecast& forecast = parts.forecasts[static_cast<int>(part)];
      out.emplace_back();
      if (resampled)
        ResampleForecastInto(input.frames.back().joints, forecast, native_rate, input.frame_rate,
                             &out.back());
      else
        out.back() = std::move(forecast);
      out.back().out_of_distribution = parts.out_of_distribution;
    }
    return out;
  };
  std::vector<Curve> curves = EvaluateCurves(parts_alone, shown.size(), trials, input_frames, lead_frames);
  std::map<std::string, Curve> out;
  for (size_t i = 0; i < shown.size(); ++i)
    out[std::string("served_part_") + model::Name(shown[i])] = std::move(curves[i]);
  return out;
}

ModelEvaluation EvaluateModel(const model::ForecastModel& m, const std::vector<Trial>& trials,
                              const std::vector<int>& all_input_frames, int lead_frames) {
  ModelEvaluation e;
  e.trials = static_cast<int>(trials.size());
  e.lead_frames = lead_frames;
  const std::vector<TestTrial> test = PrepareTestTrials(trials, m.onset, &e.trials_without_reach);
  e.reconstruction_palm_error = ReconstructionError(m, test);
  const std::shared_ptr<const model::ForecastModel> shared(&m, [](const model::ForecastModel*) {});
  const ServedPredictor served_parts(shared);
  const NativeRatePredictor served(std::make_unique<ServedPredictor>(shared), m.frame_rate);
  const NativeRatePredictor learned(std::make_unique<LearnedPredictor>(shared), m.frame_rate);
  // The rules forecast as far ahead in time as the model, at the fastest rate among the trials; the lengths
  // measured are those the model can take at every trial's rate.
  double fastest = 0;
  int shortest = 0;
  for (const TestTrial& t : test) {
    fastest = std::max(fastest, t.trial->frame_rate);
    shortest = std::max(shortest, served.MinInputFramesAt(t.trial->frame_rate));
  }
  std::vector<int> input_frames;
  for (int n : all_input_frames)
    if (n >= shortest) input_frames.push_back(n);
  if (fastest == 0) fastest = m.frame_rate;
  const int horizon = static_cast<int>(std::lround(m.max_horizon_frames * fastest / m.frame_rate));
  const ConstantVelocityPredictor cv(horizon);
  const MinJerkReachPredictor reach(horizon, m.serving.reach_peak_speed);
  std::vector<TargetCall> calls;
  e.methods["served"] = EvaluateCurve(served, test, input_frames, lead_frames, &calls);
  e.methods["learned"] = EvaluateCurve(learned, test, input_frames, lead_frames);
  e.methods["constant_velocity"] = EvaluateCurve(cv, test, input_frames, lead_frames);
  e.methods["gaze_reach"] = EvaluateCurve(reach, test, input_frames, lead_frames);
  e.methods.merge(EvaluateServedParts(served_parts, test, input_frames, lead_frames));
  e.calibration = MeasureCalibration(calls);
  return e;
}

nlohmann::json ToJson(const ModelEvaluation& e) {
  nlohmann::json methods = nlohmann::json::object();
  for (const auto& [name, curve] : e.methods) {
    nlohmann::json rows = nlohmann::json::object();
    for (const auto& [n, v] : curve)
      if (v.trials > 0)  // a length no trial counts at is absent
        rows[std::to_string(n)] = {{"trials", v.trials},
                                   {"end_pose_error_m", v.end_pose},
                                   {"average_error_m", v.average},
                                   {"target_correct", v.target_correct},
                                   {"out_of_distribution_fraction", v.out_of_distribution}};
    methods[name] = rows;
  }
  nlohmann::json bins = nlohmann::json::array();
  for (const ReliabilityBin& b : e.calibration.bins)
    bins.push_back(
        {{"forecasts", b.forecasts}, {"mean_probability", b.mean_probability}, {"accuracy", b.accuracy}});
  nlohmann::json by_length = nlohmann::json::object();
  for (const auto& [n, c] : e.calibration.by_length) by_length[std::to_string(n)] = ToJson(c);
  return {{"trials", e.trials},
          {"trials_without_reach", e.trials_without_reach},
          {"lead_frames", e.lead_frames},
          {"vqvae_reconstruction_palm_error_m", e.reconstruction_palm_error},
          {"methods", methods},
          {"calibration", {{"all", ToJson(e.calibration.all)}, {"by_length", by_length}, {"bins", bins}}}};
}

}  // namespace gazecast::eval
