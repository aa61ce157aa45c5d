#include "gazecast/train/goal_trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "gazecast/core/trial_window.hpp"
#include "gazecast/model/features.hpp"
#include "gazecast/model/loss.hpp"
#include "gazecast/train/optimizer.hpp"

namespace gazecast::train {

using namespace model;

namespace {

struct GoalSample {
  GoalQuery query;
  Eigen::Matrix<double, 1, kGoalOutputDims> target;
  Eigen::Vector3d palm;  // canonical, at contact
  double seconds = 0;
};

// A window of `n` frames from `start`; none when gaze does not name the reaching hand's target.
std::optional<GoalSample> Sample(const Trial& trial, int start, int n) {
  const PredictorInput input = TrialWindow(trial, start, n);
  const CanonicalWindow w = MakeCanonicalWindow(input.frames, input.objects);
  int object = -1;
  const auto query = QueryFor(input.frames, input.objects, w, trial.frame_rate, &object);
  if (!query || trial.objects[object].id != trial.TargetOf(query->hand)) return std::nullopt;
  const Frame contact = TrialWindow(trial, trial.contact_frame, 1).frames.front();
  GoalSample s{*query,
               {},
               w.frame.ToCanonical(Eigen::Vector3d(PalmPosition(contact.joints, query->hand))),
               (trial.contact_frame - (start + n - 1)) / trial.frame_rate};
  s.target = GoalTarget(s.query, s.palm, s.seconds);
  return s;
}

}  // namespace

nlohmann::json TrainGoalNet(ForecastModel* model, const std::vector<PreparedTrial>& train,
                            const std::vector<PreparedTrial>& held_out, const TrainOptions& o) {
  if (!model->goal_net) model->goal_net = std::make_unique<GoalNet<float>>(o.goal_hidden, o.seed + 2);
  GoalNet<float>& net = *model->goal_net;
  Rng rng = Rng::Stream(o.seed, 3);
  AdamWOptions adam_options;
  adam_options.lr = o.goal_lr;
  adam_options.weight_decay = o.weight_decay;
  adam_options.warmup_steps = std::min(o.warmup_steps, std::max(1, o.goal_steps / 10));
  adam_options.total_steps = o.goal_steps;
  AdamW<float> adam(adam_options, net.arena().size());
  Progress* progress = o.progress;
  double loss_sum = 0;
  int logged = 0;
  nlohmann::json metrics;
  const auto start_time = std::chrono::steady_clock::now();
  auto last = start_time;
  for (int step = 0; step < o.goal_steps; ++step) {
    Mat<float> x(o.goal_batch, kGoalFeatureDims), y(o.goal_batch, kGoalOutputDims);
    for (int b = 0; b < o.goal_batch;) {
      const PreparedTrial& p = train[rng.Int(0, static_cast<int>(train.size()) - 1)];
      const Trial trial = o.augment.Any() ? Augment(p.trial, o.augment, rng) : p.trial;
      const int onset = o.augment.Any() ? DetectedOnset(trial, model->onset) : p.onset;
      if (onset < 0) continue;
      const int start = onset - rng.Int(-o.late_start_frames, model->lead_frames);
      if (trial.contact_frame - start < kFramesPerCode) continue;
      const auto s = Sample(trial, start, rng.Int(kFramesPerCode, trial.contact_frame - start));
      if (!s) continue;
      x.row(b) = s->query.features.transpose().cast<float>();
      y.row(b) = s->target.cast<float>();
      ++b;
    }
    net.arena().ZeroGrad();
    Mat<float> dy;
    loss_sum += SmoothL1(net.Forward(x), y, 0.1f, &dy);
    net.Backward(dy);
    ClipGradNorm(&net.arena(), o.clip_norm);
    adam.Update(&net.arena(), step);
    ++logged;
    if ((step + 1) % o.log_every == 0 || step + 1 == o.goal_steps) {
      const auto now = std::chrono::steady_clock::now();
      if (progress) {
        progress->Done("goal", logged, std::chrono::duration<double>(now - last).count());
        char line[128];
        std::snprintf(line, sizeof line, "goal step %5d/%d  loss %.4f", step + 1, o.goal_steps,
                      loss_sum / logged);
        progress->Line(line);
      }
      if (!metrics.contains("first_loss")) metrics["first_loss"] = loss_sum / logged;
      metrics["final_loss"] = loss_sum / logged;
      loss_sum = 0, logged = 0, last = now;
    }
  }
  metrics["steps"] = o.goal_steps;
  metrics["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  if (!held_out.empty()) {  // palm error of the goal against the object's centre, windows from the onset
    double goal_error = 0, centre_error = 0, time_error = 0;
    int samples = 0;
    for (const PreparedTrial& p : held_out)
      for (int n = 8; p.onset + n <= p.trial.contact_frame; n += 8) {
        const auto s = Sample(p.trial, p.onset, n);
        if (!s) continue;
        const Mat<float> out = net.Apply(s->query.features.transpose().cast<float>());
        const Goal g = GoalFromOutput(s->query, out.cast<double>());
        goal_error += (g.palm - s->palm).norm(), centre_error += (s->query.centre - s->palm).norm();
        time_error += std::abs(g.seconds - s->seconds), ++samples;
      }
    if (samples > 0)
      metrics["held_out"] = {{"windows", samples},
                             {"goal_palm_error_m", goal_error / samples},
                             {"object_centre_palm_error_m", centre_error / samples},
                             {"time_to_contact_error_s", time_error / samples}};
  }
  return metrics;
}

}  // namespace gazecast::train
