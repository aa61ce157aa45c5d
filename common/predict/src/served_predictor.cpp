#include "gazecast/predict/served_predictor.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "gazecast/core/held_frames.hpp"
#include "gazecast/core/kinematics.hpp"

namespace gazecast {

using model::BlendSchedule;
using model::BlendWeights;
using model::Component;
using model::GazeAgreement;

namespace {

constexpr double kMinReachDuration = 0.3;  // s
constexpr double kMovedGoal = 0.02;        // m: a learned end this far from the palm is a reach

int Index(Component c) {
  return static_cast<int>(c);
}

// Each hand whose learned end palm is away from where it is now reaches there, timed by the learned forecast.
Forecast LearnedReach(const PredictorInput& input, const std::vector<Frame>& held, const Forecast& learned,
                      int horizon) {
  ReachGoals goals;
  const double duration = std::max(kMinReachDuration, learned.time_to_contact);
  for (Side side : {Side::kLeft, Side::kRight}) {
    const Eigen::Vector3d goal = PalmPosition(learned.end_pose, side);
    if ((goal - PalmPosition(held.back().joints, side)).norm() > kMovedGoal)
      goals.Add({side, goal, duration});
  }
  Forecast f;
  f.moving_hand = learned.moving_hand;
  f.frames = MinJerkReaches(held, input.frame_rate, goals, horizon);
  f.end_pose = f.frames.back();
  f.time_to_contact = f.frames.size() / input.frame_rate;
  ChooseTarget(input.objects, &f);
  return f;
}

// The reaching hand goes where the goal network puts its palm at contact, timed by it; without a goal
// network or gaze, this is the gaze reach.
Forecast GoalReach(const PredictorInput& input, const std::vector<Frame>& held, const model::ForecastModel& m,
                   const model::CanonicalWindow& w, const Forecast& gaze_reach, int horizon) {
  if (!m.goal_net) return gaze_reach;
  const auto query = model::QueryFor(held, input.objects, w, input.frame_rate);
  if (!query) return gaze_reach;
  const model::Mat<float> out = m.goal_net->Apply(query->features.transpose().cast<float>());
  const model::Goal goal = model::GoalFromOutput(*query, out.cast<double>());
  Forecast f;
  f.moving_hand = query->hand;
  f.frames = MinJerkReaches(
      held, input.frame_rate,
      ReachGoals({query->hand, w.frame.ToWorld(goal.palm), std::max(kMinReachDuration, goal.seconds)}),
      horizon);
  f.end_pose = f.frames.back();
  f.time_to_contact = f.frames.size() / input.frame_rate;
  ChooseTarget(input.objects, &f);
  return f;
}

bool Usable(const BlendWeights& w) {
  double sum = 0;
  for (double x : w) sum += x;
  return sum > 0 && *std::min_element(w.begin(), w.end()) >= -1e-9;  // a fit's rounding may leave -1e-17
}

}  // namespace

Forecast Blend(const ServedParts& parts, const BlendSchedule& schedule,
               const std::vector<SceneObject>& objects, double frame_rate) {
  double total = 0, mean_length = 0;
  size_t length = 1;
  int heaviest = 0;
  for (int c = 0; c < model::kComponents; ++c) {
    if (schedule.far[c] <= 0) continue;
    total += schedule.far[c];
    length = std::max(length, parts.forecasts[c].frames.size());
    mean_length += schedule.far[c] * parts.forecasts[c].frames.size();
    if (schedule.far[c] > schedule.far[heaviest]) heaviest = c;
  }
  Forecast out;
  out.frames.assign(length, Pose::Zero());
  for (size_t k = 0; k < length; ++k) {
    const BlendWeights weights = schedule.At(k);
    double sum = 0;
    for (double w : weights) sum += std::max(w, 0.0);
    for (int c = 0; c < model::kComponents; ++c) {
      if (weights[c] <= 0) continue;
      const auto& frames = parts.forecasts[c].frames;
      out.frames[k] += weights[c] / sum * frames[std::min(k, frames.size() - 1)];
    }
  }
  out.end_pose = out.frames.back();
  out.time_to_contact = mean_length / total / frame_rate;
  out.moving_hand = parts.forecasts[heaviest].moving_hand;
  out.out_of_distribution = parts.out_of_distribution;
  ChooseTarget(objects, &out);
  return out;
}

ServedPredictor::ServedPredictor(std::shared_ptr<const model::ForecastModel> model)
    : ServedPredictor(model, model->serving.grasp_offsets) {}

ServedPredictor::ServedPredictor(std::shared_ptr<const model::ForecastModel> model, const GraspOffsets& grasp)
    : learned_(model),
      constant_velocity_(model->max_horizon_frames),
      gaze_reach_(model->max_horizon_frames, model->serving.reach_peak_speed),
      timed_reach_(model->max_horizon_frames, model->serving.reach_peak_speed, kMinReachDuration,
                   /*observed_timing=*/true, grasp) {}

ServedParts ServedPredictor::Parts(const PredictorInput& input, ForecastMemory* memory) const {
  return PartsFrom(input, learned_.Run(input, memory));
}

ServedParts ServedPredictor::PartsFrom(const PredictorInput& input, LearnedForecast&& learned) const {
  ServedParts parts;
  parts.input_frames = static_cast<int>(input.frames.size());
  parts.input_reconstruction_error = learned.input_reconstruction_error;
  const model::ServingParams& serving = learned_.Model().serving;
  parts.out_of_distribution = serving.fitted && learned.input_reconstruction_error > serving.ood_threshold_m;
  thread_local std::vector<Frame> held;  // read only in this call; its capacity is kept for the next
  HoldLastTrackedInto(input.frames, &held);
  parts.forecasts[Index(Component::kLearnedReach)] =
      LearnedReach(input, held, learned.forecast, MaxHorizonFrames());
  parts.forecasts[Index(Component::kConstantVelocity)] = constant_velocity_.Predict(input);
  parts.forecasts[Index(Component::kGazeReach)] = gaze_reach_.PredictHeld(input, held);
  parts.forecasts[Index(Component::kTimedReach)] = timed_reach_.PredictHeld(input, held);
  parts.forecasts[Index(Component::kGoalReach)] =
      GoalReach(input, held, learned_.Model(), learned.window, parts.forecasts[Index(Component::kGazeReach)],
                MaxHorizonFrames());
  const SceneObject* gazed = GazedObject(input.frames, input.objects);
  parts.gazed_object_id = gazed ? gazed->id : -1;
  parts.gazed_label_known = Grasp().Knows(gazed);
  parts.agreement = !gazed ? GazeAgreement::kNoGaze
                           : (learned.forecast.target_object_id == gazed->id ? GazeAgreement::kAgrees
                                                                             : GazeAgreement::kDisagrees);
  parts.forecasts[Index(Component::kLearned)] = std::move(learned.forecast);
  return parts;
}

Forecast ServedPredictor::PredictReusing(const PredictorInput& input, ForecastMemory* memory) const {
  return Serve(input, Parts(input, memory));
}

void ServedPredictor::PredictEach(const std::vector<ForecastRequest>& requests,
                                  const ResultSink& sink) const {
  learned_.RunEach(requests, [&](size_t i, LearnedResult learned) {
    ForecastResult result;
    result.error = std::move(learned.error);
    if (result.error.empty()) {
      try {
        result.forecast =
            Serve(*requests[i].input, PartsFrom(*requests[i].input, std::move(learned.learned)));
      } catch (const std::exception& e) {
        result.error = e.what();
      }
    }
    sink(i, std::move(result));
  });
}

Forecast ServedPredictor::Serve(const PredictorInput& input, const ServedParts& parts) const {
  const model::ServingParams& serving = learned_.Model().serving;
  BlendSchedule schedule = model::RuleSchedule(parts.agreement);
  if (serving.fitted) {
    const BlendSchedule& fitted = serving.Schedule(parts.input_frames, parts.agreement,
                                                   parts.out_of_distribution, parts.gazed_label_known);
    if (Usable(fitted.near) && Usable(fitted.far)) schedule = fitted;
  }
  Forecast f = Blend(parts, schedule, input.objects, input.frame_rate);
  if (!serving.calibration.empty() && f.target_object_id >= 0)
    f.target_probability = model::Calibrated(
        serving.calibration,
        model::CalibrationFeatures(f.target_probability, f.target_object_id == parts.gazed_object_id,
                                   parts.agreement != GazeAgreement::kNoGaze, parts.input_frames,
                                   parts.out_of_distribution));
  return f;
}

}  // namespace gazecast
