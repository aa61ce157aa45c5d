#include "gazecast/predict/min_jerk_reach.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gazecast/core/held_frames.hpp"
#include "gazecast/core/kinematics.hpp"
#include "gazecast/predict/reach_timing.hpp"

namespace gazecast {

namespace {

constexpr int kMeanVelocityFrames = 4;
constexpr int kFittedVelocityFrames = 6;
constexpr int kFewestFittedFrames = 4;  // a quadratic through 3 frames follows their noise

// Palm position along x(t) = p0 + v0 t + b3 u³ + b4 u⁴ + b5 u⁵, u = t / T, with x(T) = goal and zero
// velocity and acceleration at T (and zero acceleration at 0).
struct Quintic {
  Eigen::Vector3d p0, v0, b3, b4, b5;
  double duration = 1.0;

  Quintic() = default;
  Quintic(const Eigen::Vector3d& from, const Eigen::Vector3d& velocity, const Eigen::Vector3d& goal, double T)
      : p0(from), v0(velocity), duration(T) {
    const Eigen::Vector3d h = goal - p0 - v0 * T, r = -v0 * T;
    b3 = 10 * h - 4 * r, b4 = 7 * r - 15 * h, b5 = 6 * h - 3 * r;
  }
  Eigen::Vector3d At(double t) const {
    t = std::min(t, duration);
    const double u = t / duration;
    return p0 + v0 * t + b3 * std::pow(u, 3) + b4 * std::pow(u, 4) + b5 * std::pow(u, 5);
  }
};

}  // namespace

Eigen::Vector3d StartPalmVelocity(const std::vector<Frame>& held, double frame_rate, Side hand,
                                  StartVelocity start) {
  const int n = static_cast<int>(held.size());
  const Eigen::Vector3d now = PalmPosition(held.back().joints, hand);
  const int fitted = std::min(kFittedVelocityFrames, n);
  // a held pose is no measurement: through it the quadratic would bend back
  const bool all_tracked =
      std::all_of(held.end() - fitted, held.end(), [hand](const Frame& f) { return f.Tracked(hand); });
  if (start == StartVelocity::kFittedAtNewest && fitted >= kFewestFittedFrames && all_tracked) {
    // p(t) = c0 + c1 t + c2 t² by least squares over frames t = -(fitted - 1) … 0; c1 is the velocity
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d moments = Eigen::Matrix3d::Zero();  // column i: Σ tⁱ (p(t) − now)
    for (int r = 0; r < fitted; ++r) {
      const double t = r - (fitted - 1);
      const Eigen::Vector3d powers(1, t, t * t);
      normal += powers * powers.transpose();
      moments += (PalmPosition(held[n - fitted + r].joints, hand) - now) * powers.transpose();
    }
    const Eigen::Vector3d slope_weights = normal.inverse().col(1);  // normal is symmetric
    return moments * slope_weights * frame_rate;
  }
  const int back = std::min(kMeanVelocityFrames, n - 1);
  if (back <= 0) return Eigen::Vector3d::Zero();
  return (now - PalmPosition(held[n - 1 - back].joints, hand)) * frame_rate / back;
}

void ReachGoals::Add(const ReachGoal& goal) {
  for (const ReachGoal& g : *this)
    if (g.hand == goal.hand) throw std::invalid_argument("a reach has one goal per hand");
  if (count_ == kCapacity) throw std::invalid_argument("a reach has at most one goal per hand");
  goals_[count_++] = goal;
}

std::vector<Pose> MinJerkReaches(const std::vector<Frame>& held, double frame_rate, const ReachGoals& goals,
                                 int horizon, StartVelocity start) {
  std::vector<Pose> frames;
  MinJerkReachesInto(held, frame_rate, goals, horizon, start, &frames);
  return frames;
}

void MinJerkReachesInto(const std::vector<Frame>& held, double frame_rate, const ReachGoals& goals,
                        int horizon, StartVelocity start, std::vector<Pose>* out) {
  const Pose& now = held.back().joints;
  std::array<Quintic, ReachGoals::kCapacity> paths;
  long longest = 1;
  for (size_t i = 0; i < goals.size(); ++i) {
    const ReachGoal& g = goals[i];
    paths[i] = Quintic(PalmPosition(now, g.hand), StartPalmVelocity(held, frame_rate, g.hand, start),
                       g.palm_goal, g.duration);
    longest = std::max(longest, std::lround(g.duration * frame_rate));
  }
  const int frames = static_cast<int>(std::min<long>(longest, horizon));
  out->clear();
  out->reserve(static_cast<size_t>(std::max(0, frames)));
  for (int k = 1; k <= frames; ++k) {
    // The longest reach's last frame is its end (at rest on the goal) unless the horizon cuts it short.
    const double t = k == longest ? INFINITY : k / frame_rate;
    Pose pose = now;
    for (size_t i = 0; i < goals.size(); ++i) {
      const int offset = static_cast<int>(goals[i].hand) * kHandDims;
      const Eigen::Vector3d shift = paths[i].At(t) - paths[i].p0;
      for (int j = 0; j < kJointsPerHand; ++j) pose.segment<3>(offset + 3 * j) += shift;
    }
    out->push_back(pose);
  }
}

void MinJerkForecastInto(const std::vector<Frame>& held, double frame_rate, const ReachGoals& goals,
                         int horizon, StartVelocity start, Side moving_hand,
                         const std::vector<SceneObject>& objects, Forecast* out) {
  ResetKeepingCapacity(out);
  out->moving_hand = moving_hand;
  MinJerkReachesInto(held, frame_rate, goals, horizon, start, &out->frames);
  out->end_pose = out->frames.back();
  out->time_to_contact = out->frames.size() / frame_rate;
  ChooseTarget(objects, out);
}

Forecast MinJerkReachPredictor::Predict(const PredictorInput& input) const {
  return PredictHeld(input, HeldLastTracked(input.frames));
}

Forecast MinJerkReachPredictor::PredictHeld(const PredictorInput& input,
                                            const std::vector<Frame>& held) const {
  Forecast forecast;
  PredictHeldInto(input, held, &forecast);
  return forecast;
}

void MinJerkReachPredictor::PredictHeldInto(const PredictorInput& input, const std::vector<Frame>& held,
                                            Forecast* out) const {
  const int n = static_cast<int>(input.frames.size());
  if (n < MinInputFrames())
    throw std::invalid_argument("the minimum-jerk reach needs at least 2 input frames");
  if (held.size() != input.frames.size())
    throw std::invalid_argument("the minimum-jerk reach's held frames are not its input's");
  const Pose& now = held.back().joints;
  const SceneObject* target = GazedObject(input.frames, input.objects);
  if (!target) {
    ResetKeepingCapacity(out);
    out->moving_hand = MovingHand(input.frames);
    out->frames.push_back(now);
    out->end_pose = now;
    out->time_to_contact = 1.0 / input.frame_rate;
    ChooseTarget(input.objects, out);
    return;
  }
  const Side hand = ReachingHand(held, target->Centre());
  const Eigen::Vector3d goal = grasp_.GraspPoint(*target, PalmPosition(now, hand), hand);
  const double distance = (goal - PalmPosition(now, hand)).norm();
  double duration = std::max(min_duration_, 1.875 * distance / peak_speed_);
  if (observed_timing_)
    if (const auto left = ObservedTimeLeft(held, input.frame_rate, hand, goal, peak_speed_))
      duration = std::max(1.0 / input.frame_rate, *left);
  MinJerkForecastInto(held, input.frame_rate, ReachGoals({hand, goal, duration}), horizon_, start_, hand,
                      input.objects, out);
}

}  // namespace gazecast
