#include "gazecast/eval/runner.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstddef>
#include <memory>
#include <set>
#include <stdexcept>
#include <tuple>

#include "gazecast/core/reach_tracker.hpp"
#include "gazecast/eval/gaze_diagnostics.hpp"
#include "gazecast/eval/metrics.hpp"
#include "gazecast/eval/model_evaluation.hpp"
#include "gazecast/eval/serving_fit.hpp"
#include "gazecast/predict/constant_velocity.hpp"
#include "gazecast/predict/learned_predictor.hpp"
#include "gazecast/predict/min_jerk_reach.hpp"
#include "gazecast/predict/served_predictor.hpp"
#include "gazecast/train/goal_trainer.hpp"
#include "gazecast/train/training_data.hpp"

namespace gazecast::eval {

namespace {

double Since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::string Label(const EvalSplit& s) {
  return s.setting == "CM" ? std::string("CM") : s.setting + " fold " + std::to_string(s.index + 1);
}

// Name order with a name's trailing number read as a number: S99 before S100 (string order puts S100
// between S10 and S11).
bool NaturalLess(const std::string& a, const std::string& b) {
  auto split = [](const std::string& s) {
    size_t digits = s.size();
    while (digits > 0 && std::isdigit(static_cast<unsigned char>(s[digits - 1]))) --digits;
    size_t number = digits;
    while (number + 1 < s.size() && s[number] == '0') ++number;  // leading zeros
    return std::make_tuple(s.substr(0, digits), s.size() - number, s.substr(number), s);
  };
  return split(a) < split(b);
}

// The split's last `count` training subjects in natural name order, at most all but one: they fit the
// served blend.
std::vector<std::string> ValidationSubjects(const EvalSplit& split, int count) {
  std::vector<std::string> names = split.train_subjects;
  std::sort(names.begin(), names.end(), NaturalLess);
  const size_t n = std::min(names.size() - 1, static_cast<size_t>(std::max(count, 0)));
  return {names.end() - static_cast<std::ptrdiff_t>(n), names.end()};
}

// A split trains and tests at its data's one rate; a test trial at another would be cut and timed in frames
// that are not the model's.
double OneFrameRate(const EvalSplit& split) {
  const double rate = train::CommonFrameRate(split.train);
  for (const auto& group : split.tests)
    for (const Trial& t : group.trials)
      if (!SameFrameRate(t.frame_rate, rate))
        throw std::invalid_argument(
            "test trial " + t.subject + " " + t.motion + " is at " + std::to_string(t.frame_rate) +
            " Hz, the training trials at " + std::to_string(rate) +
            " Hz: gazecast eval needs one rate (scripts/resample-trials.py makes one)");
  return rate;
}

}  // namespace

std::vector<FoldResult> RunSplit(const EvalSplit& split, const RunConfig& c) {
  Progress* progress = c.train.progress;
  CheckNoLeak(split, kHeldOutMotions);
  const double frame_rate = OneFrameRate(split);
  const std::string label = Label(split);
  std::vector<FoldResult> out;
  std::vector<std::vector<TestTrial>> tests;
  for (const auto& g : split.tests) {
    FoldResult f;
    f.setting = split.setting, f.fold = g.fold;
    f.train_subjects = split.train_subjects, f.test_subjects = g.subjects;
    f.train_trials = static_cast<int>(split.train.size()), f.test_trials = static_cast<int>(g.trials.size());
    out.push_back(std::move(f));
    tests.push_back(PrepareTestTrials(g.trials, OnsetConfig{}));
    out.back().gaze_on_target = GazeOnTargetFraction(tests.back(), c.input_frames, c.lead_frames);
  }
  auto measure = [&](const std::string& method, auto&& curve_of) {
    for (size_t i = 0; i < out.size(); ++i) out[i].methods[method] = curve_of(tests[i]);
  };

  const int rule_horizon = FramesAtRate(60, 30.0, frame_rate);  // 2 s
  const ConstantVelocityPredictor cv(rule_horizon);
  const MinJerkReachPredictor reach(rule_horizon, c.reach_peak_speed);
  measure("constant_velocity",
          [&](const auto& t) { return EvaluateCurve(cv, t, c.input_frames, c.lead_frames); });
  measure("min_jerk_reach",
          [&](const auto& t) { return EvaluateCurve(reach, t, c.input_frames, c.lead_frames); });

  // Only the split's training trials reach training: normalisation, VQ-VAE, generators; its last
  // validation subjects are kept from the networks to fit the served blend on.
  std::vector<Trial> fit_trials, validation;
  const std::vector<std::string> validation_subjects = ValidationSubjects(split, c.validation_subjects);
  const std::set<std::string> held_for_validation(validation_subjects.begin(), validation_subjects.end());
  for (const Trial& t : split.train)
    (held_for_validation.count(t.subject) ? validation : fit_trials).push_back(t);
  for (auto& f : out) f.validation_subjects = validation_subjects;
  model::GeneratorConfig gen = c.generator;
  std::shared_ptr<model::ForecastModel> m = model::ForecastModel::Create(c.vq, gen, c.train.seed);
  m->lead_frames = std::max(m->lead_frames, c.lead_frames);
  m->frame_rate = frame_rate;
  const std::vector<train::PreparedTrial> train = train::PrepareTrials(fit_trials, m->onset);
  train::FitNormalizer(m.get(), train);
  if (progress)
    progress->Line(label + ": training the VQ-VAE on " + std::to_string(train.size()) + " trials of " +
                   std::to_string(split.train_subjects.size()) + " subjects");
  auto t0 = std::chrono::steady_clock::now();
  nlohmann::json training = {{"vqvae", train::TrainVqVae(m.get(), train, c.train)}};
  const double vq_seconds = Since(t0);
  training["vqvae_seconds"] = vq_seconds;
  training["codebook_train"] = train::MeasureCodebook(*m, train);
  measure("vqvae_floor",
          [&](const auto& t) { return ReconstructionFloor(*m, t, c.input_frames, c.lead_frames); });

  for (const auto& variant : c.variants) {
    gen.fusion = model::ParseFusion(variant);
    m->generator = std::move(model::ForecastModel::Create(c.vq, gen, c.train.seed)->generator);
    m->generator_config = gen;
    if (progress) progress->Line(label + ": training generator '" + variant + "'");
    t0 = std::chrono::steady_clock::now();
    nlohmann::json g = train::TrainGenerator(m.get(), train, {}, c.train);
    const double seconds = Since(t0);
    g["seconds"] = seconds;
    t0 = std::chrono::steady_clock::now();
    const LearnedPredictor learned(m);
    measure(variant, [&](const auto& t) { return EvaluateCurve(learned, t, c.input_frames, c.lead_frames); });
    if (variant == c.served_variant && !validation.empty()) {
      if (progress) progress->Line(label + ": training the goal network, fitting the served blend");
      g["goal"] = train::TrainGoalNet(m.get(), train, {}, c.train);
      m->serving = FitServing(*m, validation, c.serving_fit, fit_trials);
      const ServedPredictor served(m);
      measure("served",
              [&](const auto& t) { return EvaluateCurve(served, t, c.input_frames, c.lead_frames); });
      for (size_t i = 0; i < out.size(); ++i)
        out[i].methods.merge(EvaluateServedParts(served, tests[i], c.input_frames, c.lead_frames));
      g["serving"] = model::ToJson(m->serving);
    }
    g["eval_seconds"] = Since(t0);
    training["generator_" + variant] = g;
    if (progress && !out.empty() && out[0].methods[variant].count(c.input_frames.front())) {
      const auto& e = out[0].methods[variant].at(c.input_frames.front());
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s: '%s' end-pose error at %d input frames %.4f m (%d trials)",
                    label.c_str(), variant.c_str(), c.input_frames.front(), e.end_pose, e.trials);
      progress->Line(buf);
    }
  }
  for (auto& f : out) f.training = training;
  return out;
}

}  // namespace gazecast::eval
