#include "gazecast/eval/metrics.hpp"

#include <algorithm>
#include <stdexcept>

#include "gazecast/core/held_frames.hpp"
#include "gazecast/core/trial_window.hpp"
#include "gazecast/model/config.hpp"
#include "gazecast/model/features.hpp"

namespace gazecast::eval {

std::optional<TestTrial> PrepareTestTrial(const Trial& trial, const OnsetConfig& onset) {
  TestTrial p;
  p.trial = &trial;
  p.onset = DetectedOnset(trial, onset);
  if (p.onset < 0) return std::nullopt;
  p.truth = HeldLastTracked(trial.frames);
  return p;
}

std::vector<TestTrial> PrepareTestTrials(const std::vector<Trial>& trials, const OnsetConfig& onset,
                                         int* without_reach) {
  std::vector<TestTrial> out;
  int missing = 0;
  for (const auto& t : trials) {
    if (std::optional<TestTrial> p = PrepareTestTrial(t, onset))
      out.push_back(std::move(*p));
    else
      ++missing;
  }
  if (without_reach) *without_reach = missing;
  return out;
}

bool NamesATarget(const TestTrial& t, int object_id) {
  const auto& ids = t.trial->target_ids;
  return std::find(ids.begin(), ids.end(), object_id) != ids.end();
}

int FirstFutureFrame(const TestTrial& t, int input_frames, int lead_frames) {
  return t.onset - lead_frames + input_frames;
}

bool Counts(const TestTrial& t, int input_frames, int lead_frames) {
  return FirstFutureFrame(t, input_frames, lead_frames) <= t.trial->contact_frame;
}

LengthErrors ScoreForecast(const TestTrial& t, int first_future, const std::vector<Pose>& predicted) {
  const int contact = t.trial->contact_frame;
  const int rows = static_cast<int>(t.truth.size());
  const int horizon = contact - first_future + 1;
  LengthErrors e;
  e.trials = 1;
  for (int k = 0; k < horizon; ++k) {
    const Pose& p = predicted[std::min<size_t>(k, predicted.size() - 1)];
    const Pose& truth = t.truth[std::clamp(first_future + k, 0, rows - 1)].joints;
    const double d = PalmError(p, truth);
    e.average += d;
    if (k == horizon - 1) e.end_pose = d;
  }
  e.average /= horizon;
  return e;
}

namespace {

void Accumulate(LengthErrors* sum, const LengthErrors& e, bool target_correct,
                bool out_of_distribution = false) {
  sum->trials += e.trials, sum->end_pose += e.end_pose, sum->average += e.average;
  sum->target_correct += target_correct ? 1 : 0;
  sum->out_of_distribution += out_of_distribution ? 1 : 0;
}

void Finish(Curve* curve) {
  for (auto& [n, e] : *curve)
    if (e.trials > 0)
      e.end_pose /= e.trials, e.average /= e.trials, e.target_correct /= e.trials,
          e.out_of_distribution /= e.trials;
}

}  // namespace

Curve EvaluateCurve(const Predictor& predictor, const std::vector<TestTrial>& trials,
                    const std::vector<int>& input_frames, int lead_frames, std::vector<TargetCall>* calls) {
  const auto one = [&](const PredictorInput& input) {
    return std::vector<Forecast>{predictor.Predict(input)};
  };
  return std::move(EvaluateCurves(one, 1, trials, input_frames, lead_frames, calls).front());
}

std::vector<Curve> EvaluateCurves(const ForecastsOfWindow& forecasts, size_t count,
                                  const std::vector<TestTrial>& trials, const std::vector<int>& input_frames,
                                  int lead_frames, std::vector<TargetCall>* calls) {
  std::vector<Curve> curves(count);
  for (Curve& curve : curves)
    for (int n : input_frames) curve[n];  // a length no trial counts at stays, with 0 trials
  for (int n : input_frames)
    for (const auto& t : trials) {
      if (!Counts(t, n, lead_frames)) continue;
      const int start = t.onset - lead_frames;
      std::vector<Forecast> made = forecasts(TrialWindow(*t.trial, start, n));
      if (made.size() != count)
        throw std::logic_error("EvaluateCurves: a window gave the wrong number of forecasts");
      for (size_t i = 0; i < count; ++i) {
        Forecast& f = made[i];
        if (f.frames.empty())  // nothing predicted: the last input frame holds
          f.frames.push_back(
              t.truth[std::clamp(start + n - 1, 0, static_cast<int>(t.truth.size()) - 1)].joints);
        const bool correct = NamesATarget(t, f.target_object_id);
        Accumulate(&curves[i][n], ScoreForecast(t, start + n, f.frames), correct, f.out_of_distribution);
        if (calls && i == 0 && f.target_object_id >= 0) calls->push_back({n, f.target_probability, correct});
      }
    }
  for (Curve& curve : curves) Finish(&curve);
  return curves;
}

Curve ReconstructionFloor(const model::ForecastModel& m, const std::vector<TestTrial>& trials,
                          const std::vector<int>& input_frames, int lead_frames) {
  Curve curve;
  for (const auto& t : trials) {
    const int start = t.onset - lead_frames;
    const int n = (static_cast<int>(t.truth.size()) - start) / model::kFramesPerCode * model::kFramesPerCode;
    if (n == 0) continue;
    const PredictorInput window = TrialWindow(*t.trial, start, n);
    const model::CanonicalWindow w = model::MakeCanonicalWindow(window.frames, window.objects);
    const Eigen::MatrixXd recon = m.normalizer.Denormalise(
        m.vqvae->Decode(m.vqvae->Encode(model::PoseFeatures(m.normalizer, w, 0, n))));
    const Side moving_hand = MovingHand(t.trial->frames);
    for (int frames : input_frames) {
      if (!Counts(t, frames, lead_frames)) continue;
      const int first = FirstFutureFrame(t, frames, lead_frames);
      std::vector<Pose> predicted;
      for (int k = first; k <= t.trial->contact_frame; ++k)
        predicted.push_back(w.frame.ToWorld(Pose(recon.row(std::clamp(k - start, 0, n - 1)).transpose())));
      Forecast decoded;
      decoded.end_pose = predicted.back(), decoded.moving_hand = moving_hand;
      ChooseTarget(t.trial->objects, &decoded);
      Accumulate(&curve[frames], ScoreForecast(t, first, predicted),
                 NamesATarget(t, decoded.target_object_id));
    }
  }
  for (int frames : input_frames) curve[frames];  // every length present, possibly with no trials
  Finish(&curve);
  return curve;
}

}  // namespace gazecast::eval
