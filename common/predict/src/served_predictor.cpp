#include "gazecast/predict/served_predictor.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <utility>

#include "gazecast/core/held_frames.hpp"
#include "gazecast/core/kinematics.hpp"
#include "gazecast/core/nested_scratch.hpp"

namespace gazecast {

using model::BlendSchedule;
using model::BlendWeights;
using model::Component;
using model::GazeAgreement;

namespace {

constexpr double kMinReachDuration = 0.3;  // s
constexpr double kMovedGoal = 0.02;        // m: a learned end this far from the palm is a reach
constexpr StartVelocity kServedStart = StartVelocity::kFittedAtNewest;

int Index(Component c) {
  return static_cast<int>(c);
}

// Each hand whose learned end palm is away from where it is now reaches there, timed by the learned forecast.
void LearnedReachInto(const PredictorInput& input, const std::vector<Frame>& held, const Forecast& learned,
                      int horizon, Forecast* out) {
  ReachGoals goals;
  const double duration = std::max(kMinReachDuration, learned.time_to_contact);
  for (Side side : {Side::kLeft, Side::kRight}) {
    const Eigen::Vector3d goal = PalmPosition(learned.end_pose, side);
    if ((goal - PalmPosition(held.back().joints, side)).norm() > kMovedGoal)
      goals.Add({side, goal, duration});
  }
  MinJerkForecastInto(held, input.frame_rate, goals, horizon, kServedStart, learned.moving_hand,
                      input.objects, out);
}

// The reaching hand goes where the goal network puts its palm at contact, timed by it; without a goal
// network or gaze, this is the gaze reach.
void GoalReachInto(const PredictorInput& input, const std::vector<Frame>& held, const model::ForecastModel& m,
                   const model::CanonicalWindow& w, const Forecast& gaze_reach, int horizon, Forecast* out) {
  const auto query = m.goal_net ? model::QueryFor(held, input.objects, w, input.frame_rate) : std::nullopt;
  if (!query) {
    *out = gaze_reach;
    return;
  }
  thread_local model::Mat<float> net_in, net_out;  // read only in this call; one row each
  net_in = query->features.transpose().cast<float>();
  m.goal_net->ApplyInto(net_in, &net_out);
  const model::Goal goal = model::GoalFromOutput(*query, net_out.cast<double>());
  MinJerkForecastInto(
      held, input.frame_rate,
      ReachGoals({query->hand, w.frame.ToWorld(goal.palm), std::max(kMinReachDuration, goal.seconds)}),
      horizon, kServedStart, query->hand, input.objects, out);
}

// The parts a served forecast is blended from, read only until its blend is made; their frames' capacity is
// kept for the thread's next forecast.
ServedParts& PartsOfThisThread() {
  thread_local ServedParts parts;
  return parts;
}

// The result the served PredictEach hands its sink, kept for the thread's next one at the same depth.
struct ServedResultOfEachRequest {
  ForecastResult result;
};

bool Usable(const BlendWeights& w) {
  double sum = 0;
  for (double x : w) sum += x;
  return sum > 0 && *std::min_element(w.begin(), w.end()) >= -1e-9;  // a fit's rounding may leave -1e-17
}

}  // namespace

Forecast Blend(const ServedParts& parts, const BlendSchedule& schedule,
               const std::vector<SceneObject>& objects, double frame_rate) {
  Forecast out;
  BlendInto(parts, schedule, objects, frame_rate, &out);
  return out;
}

void BlendInto(const ServedParts& parts, const BlendSchedule& schedule,
               const std::vector<SceneObject>& objects, double frame_rate, Forecast* forecast) {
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
  ResetKeepingCapacity(forecast);
  Forecast& out = *forecast;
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
}

ServedPredictor::ServedPredictor(std::shared_ptr<const model::ForecastModel> model)
    : ServedPredictor(model, model->serving.grasp_offsets) {}

ServedPredictor::ServedPredictor(std::shared_ptr<const model::ForecastModel> model, const GraspOffsets& grasp)
    : learned_(model),
      constant_velocity_(model->max_horizon_frames),
      gaze_reach_(model->max_horizon_frames, model->serving.reach_peak_speed, kMinReachDuration,
                  /*observed_timing=*/false, {}, kServedStart),
      timed_reach_(model->max_horizon_frames, model->serving.reach_peak_speed, kMinReachDuration,
                   /*observed_timing=*/true, grasp, kServedStart) {}

ServedParts ServedPredictor::Parts(const PredictorInput& input, ForecastMemory* memory) const {
  ServedParts parts;
  PartsInto(input, learned_.Run(input, memory), &parts);
  return parts;
}

void ServedPredictor::PartsInto(const PredictorInput& input, LearnedForecast&& learned,
                                ServedParts* parts) const {
  parts->input_frames = static_cast<int>(input.frames.size());
  parts->input_reconstruction_error = learned.input_reconstruction_error;
  const model::ServingParams& serving = learned_.Model().serving;
  parts->out_of_distribution = serving.fitted && learned.input_reconstruction_error > serving.ood_threshold_m;
  thread_local std::vector<Frame> held;  // read only in this call; its capacity is kept for the next
  HoldLastTrackedInto(input.frames, &held);
  std::array<Forecast, model::kComponents>& forecasts = parts->forecasts;
  LearnedReachInto(input, held, learned.forecast, MaxHorizonFrames(),
                   &forecasts[Index(Component::kLearnedReach)]);
  constant_velocity_.PredictInto(input, &forecasts[Index(Component::kConstantVelocity)]);
  gaze_reach_.PredictHeldInto(input, held, &forecasts[Index(Component::kGazeReach)]);
  timed_reach_.PredictHeldInto(input, held, &forecasts[Index(Component::kTimedReach)]);
  GoalReachInto(input, held, learned_.Model(), learned.window, forecasts[Index(Component::kGazeReach)],
                MaxHorizonFrames(), &forecasts[Index(Component::kGoalReach)]);
  const SceneObject* gazed = GazedObject(input.frames, input.objects);
  parts->gazed_object_id = gazed ? gazed->id : -1;
  parts->gazed_label_known = Grasp().Knows(gazed);
  parts->agreement = !gazed ? GazeAgreement::kNoGaze
                            : (learned.forecast.target_object_id == gazed->id ? GazeAgreement::kAgrees
                                                                              : GazeAgreement::kDisagrees);
  std::swap(forecasts[Index(Component::kLearned)], learned.forecast);  // each keeps the other's capacity
  LearnedPredictor::Recycle(std::move(learned.window));
}

Forecast ServedPredictor::PredictReusing(const PredictorInput& input, ForecastMemory* memory) const {
  Forecast forecast;
  PredictInto(input, memory, &forecast);
  return forecast;
}

void ServedPredictor::PredictInto(const PredictorInput& input, ForecastMemory* memory, Forecast* out) const {
  thread_local LearnedForecast learned;  // read only in this call; its capacity is kept for the next
  learned_.RunInto(input, memory, &learned);
  ServedParts& parts = PartsOfThisThread();
  PartsInto(input, std::move(learned), &parts);
  ServeInto(input, parts, out);
}

void ServedPredictor::PredictEach(const std::vector<ForecastRequest>& requests, ResultSink sink) const {
  if (requests.size() == 1) return Predictor::PredictEach(requests, sink);  // nothing to step together
  const NestedScratch<ServedResultOfEachRequest> call;
  learned_.RunEach(requests, [&](size_t i, LearnedResult& learned) {
    ForecastResult& result = call->result;
    result.error.assign(learned.error);
    if (result.error.empty()) {
      try {
        ServedParts& parts = PartsOfThisThread();
        PartsInto(*requests[i].input, std::move(learned.learned), &parts);
        ServeInto(*requests[i].input, parts, &result.forecast);
      } catch (const std::exception& e) {
        result.error = e.what();
      }
    }
    if (!result.error.empty()) ResetKeepingCapacity(&result.forecast);  // nothing of another request's
    sink(i, result);
  });
}

void ServedPredictor::ServeInto(const PredictorInput& input, const ServedParts& parts, Forecast* out) const {
  const model::ServingParams& serving = learned_.Model().serving;
  BlendSchedule schedule = model::RuleSchedule(parts.agreement);
  if (serving.fitted) {
    const BlendSchedule& fitted = serving.Schedule(parts.input_frames, parts.agreement,
                                                   parts.out_of_distribution, parts.gazed_label_known);
    if (Usable(fitted.near) && Usable(fitted.far)) schedule = fitted;
  }
  BlendInto(parts, schedule, input.objects, input.frame_rate, out);
  if (!serving.calibration.empty() && out->target_object_id >= 0)
    out->target_probability = model::Calibrated(
        serving.calibration,
        model::CalibrationFeatures(out->target_probability, out->target_object_id == parts.gazed_object_id,
                                   parts.agreement != GazeAgreement::kNoGaze, parts.input_frames,
                                   parts.out_of_distribution));
}

}  // namespace gazecast
