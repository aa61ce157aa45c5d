#include "gazecast/predict/min_jerk_reach.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gazecast/core/held_frames.hpp"

namespace gazecast {

Forecast MinJerkReachPredictor::Predict(const PredictorInput& input) const {
  const int n = static_cast<int>(input.frames.size());
  if (n < MinInputFrames())
    throw std::invalid_argument("the minimum-jerk reach needs at least 2 input frames");
  const std::vector<Frame> held = HeldLastTracked(input.frames);
  const Frame& now = held.back();
  Forecast forecast;
  forecast.moving_hand = MovingHand(input.frames);

  const SceneObject* target = nullptr;
  if (std::any_of(held.begin(), held.end(), [](const Frame& f) { return f.gaze_valid; })) {
    double nearest = INFINITY;
    for (const auto& o : input.objects) {
      const double d = o.DistanceTo(now.gaze);
      if (d < nearest) nearest = d, target = &o;
    }
  }
  if (!target) {
    forecast.frames.push_back(now.joints);
    forecast.end_pose = now.joints;
    forecast.time_to_contact = 1.0 / input.frame_rate;
    ChooseTarget(input.objects, &forecast);
    return forecast;
  }
  const Eigen::Vector3d goal = target->Centre();

  // Which hand: the one that has moved, else the one nearer the target.
  double path[2] = {0, 0};
  for (Side side : {Side::kLeft, Side::kRight}) {
    const int s = static_cast<int>(side);
    for (int i = 1; i < n; ++i)
      if (input.frames[i].Tracked(side) && input.frames[i - 1].Tracked(side))
        path[s] +=
            (PalmPosition(input.frames[i].joints, side) - PalmPosition(input.frames[i - 1].joints, side))
                .norm();
  }
  Side hand;
  if (std::max(path[0], path[1]) > 0.02) {
    hand = path[0] > path[1] ? Side::kLeft : Side::kRight;
  } else {
    const double dl = (PalmPosition(now.joints, Side::kLeft) - goal).norm();
    const double dr = (PalmPosition(now.joints, Side::kRight) - goal).norm();
    hand = dl < dr ? Side::kLeft : Side::kRight;
  }
  forecast.moving_hand = hand;

  // Palm position and velocity (m/s) at the last input frame, over the last few frames.
  const Eigen::Vector3d p0 = PalmPosition(now.joints, hand);
  const int back = std::min(4, n - 1);
  const Eigen::Vector3d v0 = (p0 - PalmPosition(held[n - 1 - back].joints, hand)) * input.frame_rate / back;

  const double distance = (goal - p0).norm();
  const double duration = std::max(min_duration_, 1.875 * distance / peak_speed_);
  // x(t) = p0 + v0 t + b3 u³ + b4 u⁴ + b5 u⁵, u = t / T, with x(T) = goal and zero velocity and
  // acceleration at T (and zero acceleration at 0).
  const Eigen::Vector3d h = goal - p0 - v0 * duration;
  const Eigen::Vector3d r = -v0 * duration;
  const Eigen::Vector3d b3 = 10 * h - 4 * r, b4 = 7 * r - 15 * h, b5 = 6 * h - 3 * r;
  const long whole = std::max(1L, std::lround(duration * input.frame_rate));
  const int frames = static_cast<int>(std::min<long>(whole, horizon_));
  const int offset = static_cast<int>(hand) * kHandDims;
  for (int k = 1; k <= frames; ++k) {
    // The reach's last frame is its end (at rest on the goal) unless the horizon cuts it short.
    const double t = k == whole ? duration : std::min(duration, k / input.frame_rate);
    const double u = t / duration;
    const Eigen::Vector3d p = p0 + v0 * t + b3 * std::pow(u, 3) + b4 * std::pow(u, 4) + b5 * std::pow(u, 5);
    Pose pose = now.joints;
    for (int j = 0; j < kJointsPerHand; ++j) pose.segment<3>(offset + 3 * j) += p - p0;
    forecast.frames.push_back(pose);
  }
  forecast.end_pose = forecast.frames.back();
  forecast.time_to_contact = frames / input.frame_rate;
  ChooseTarget(input.objects, &forecast);
  return forecast;
}

}  // namespace gazecast
