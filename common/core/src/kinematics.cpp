#include "gazecast/core/kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace gazecast {
namespace {

std::vector<Eigen::Vector3d> FillAndSmooth(const Trial& trial, Side side,
                                           const std::vector<Eigen::Vector3d>& raw, int window) {
  const int n = static_cast<int>(raw.size());
  std::vector<int> tracked;
  for (int i = 0; i < n; ++i)
    if (trial.frames[i].Tracked(side)) tracked.push_back(i);
  std::vector<Eigen::Vector3d> filled(n, Eigen::Vector3d::Zero());
  if (tracked.empty()) return filled;
  size_t next = 0;
  for (int i = 0; i < n; ++i) {
    while (next < tracked.size() && tracked[next] < i) ++next;
    if (next < tracked.size() && tracked[next] == i) {
      filled[i] = raw[i];
    } else if (next == 0) {
      filled[i] = raw[tracked.front()];
    } else if (next == tracked.size()) {
      filled[i] = raw[tracked.back()];
    } else {
      const int a = tracked[next - 1], b = tracked[next];
      const double w = static_cast<double>(i - a) / (b - a);
      filled[i] = (1.0 - w) * raw[a] + w * raw[b];
    }
  }
  std::vector<Eigen::Vector3d> smooth(n);
  const int half = window / 2;
  for (int i = 0; i < n; ++i) {
    const int lo = std::max(0, i - half), hi = std::min(n - 1, i + half);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int k = lo; k <= hi; ++k) sum += filled[k];
    smooth[i] = sum / static_cast<double>(hi - lo + 1);
  }
  return smooth;
}

}  // namespace

std::vector<Eigen::Vector3d> SmoothedTrack(const Trial& trial, Side side, int joint_index, int window) {
  std::vector<Eigen::Vector3d> raw;
  for (const auto& f : trial.frames) raw.push_back(f.Joint(side, joint_index));
  return FillAndSmooth(trial, side, raw, window);
}

std::vector<Eigen::Vector3d> SmoothedPalmTrack(const Trial& trial, Side side, int window) {
  std::vector<Eigen::Vector3d> raw;
  for (const auto& f : trial.frames) raw.push_back(PalmPosition(f.joints, side));
  return FillAndSmooth(trial, side, raw, window);
}

std::vector<double> Speeds(const std::vector<Eigen::Vector3d>& track, double frame_rate) {
  const int n = static_cast<int>(track.size());
  std::vector<double> speeds(n, 0.0);
  for (int i = 0; i < n; ++i) {
    const int a = std::max(0, i - 1), b = std::min(n - 1, i + 1);
    if (b > a) speeds[i] = (track[b] - track[a]).norm() * frame_rate / (b - a);
  }
  return speeds;
}

int MotionOnsetFrame(const std::vector<double>& speeds, int peak_frame, double rest_speed) {
  int i = peak_frame;
  while (i > 0 && speeds[i - 1] >= rest_speed) --i;
  return i;
}

int OfflineOnset(const Trial& trial) {
  const Side side = trial.hands == HandsUsed::kLeft ? Side::kLeft : Side::kRight;
  const auto speeds = Speeds(SmoothedPalmTrack(trial, side), trial.frame_rate);
  return MotionOnsetFrame(speeds, ArgMax(speeds, 0, trial.contact_frame + 1));
}

const SceneObject* GazedObject(const std::vector<Frame>& frames, const std::vector<SceneObject>& objects) {
  const Frame* gazed = nullptr;
  for (const Frame& f : frames)
    if (f.gaze_valid) gazed = &f;
  if (!gazed) return nullptr;
  const SceneObject* nearest = nullptr;
  double best = INFINITY;
  for (const auto& o : objects) {
    const double d = o.DistanceTo(gazed->gaze);
    if (d < best) best = d, nearest = &o;
  }
  return nearest;
}

Side ReachingHand(const std::vector<Frame>& frames, const Eigen::Vector3d& target) {
  constexpr double kMovedPath = 0.02;  // m
  double path[2] = {0, 0};
  for (Side side : {Side::kLeft, Side::kRight}) {
    const int s = static_cast<int>(side);
    for (size_t i = 1; i < frames.size(); ++i)
      if (frames[i].Tracked(side) && frames[i - 1].Tracked(side))
        path[s] += (PalmPosition(frames[i].joints, side) - PalmPosition(frames[i - 1].joints, side)).norm();
  }
  if (std::max(path[0], path[1]) > kMovedPath) return path[0] > path[1] ? Side::kLeft : Side::kRight;
  const Pose& now = frames.back().joints;
  return (PalmPosition(now, Side::kLeft) - target).norm() < (PalmPosition(now, Side::kRight) - target).norm()
             ? Side::kLeft
             : Side::kRight;
}

int ArgMax(const std::vector<double>& values, int begin, int end) {
  return static_cast<int>(std::max_element(values.begin() + begin, values.begin() + end) - values.begin());
}

}  // namespace gazecast
