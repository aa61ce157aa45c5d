#include "gazecast/model/sequence.hpp"

#include <algorithm>

#include "gazecast/kinematics.hpp"

namespace gazecast::model {

FrameArrays PrepareFrames(const std::vector<Frame>& frames) {
  const int n = static_cast<int>(frames.size());
  FrameArrays out{Eigen::MatrixXd::Zero(n, kPoseDims), Eigen::MatrixXd::Zero(n, 3)};
  for (int side = 0; side < 2; ++side) {
    int first = -1;
    for (int t = 0; t < n && first < 0; ++t)
      if (frames[t].tracked[side]) first = t;
    for (int t = 0, held = first; t < n; ++t) {
      if (frames[t].tracked[side]) held = t;
      if (held >= 0)
        out.poses.block(t, side * kHandDims, 1, kHandDims) =
            frames[held].joints.segment(side * kHandDims, kHandDims).transpose();
    }
  }
  int first = -1;
  for (int t = 0; t < n && first < 0; ++t)
    if (frames[t].gaze_valid) first = t;
  for (int t = 0, held = first; t < n; ++t) {
    if (frames[t].gaze_valid) held = t;
    if (held >= 0) out.gaze.row(t) = frames[held].gaze.transpose();
  }
  return out;
}

int DetectedOnsetFrame(const Trial& trial) {
  int onset = trial.contact_frame;
  for (Side side : {Side::kLeft, Side::kRight}) {
    if (!UsesHand(trial.hands, side)) continue;
    const auto speeds = Speeds(SmoothedPalmTrack(trial, side), trial.frame_rate);
    const int peak = ArgMax(speeds, 0, trial.contact_frame + 1);
    onset = std::min(onset, MotionOnsetFrame(speeds, peak));
  }
  return onset;
}

Eigen::MatrixXd RowsHeld(const Eigen::MatrixXd& a, int begin, int count) {
  Eigen::MatrixXd out(count, a.cols());
  const int last = static_cast<int>(a.rows()) - 1;
  for (int i = 0; i < count; ++i) out.row(i) = a.row(std::clamp(begin + i, 0, last));
  return out;
}

Eigen::MatrixXd ObjectKeypoints(const std::vector<SceneObject>& objects) {
  Eigen::MatrixXd out(static_cast<int>(objects.size()), 3 * kMaxKeypoints);
  for (size_t o = 0; o < objects.size(); ++o) {
    const auto& points = objects[o].keypoints;
    for (int k = 0; k < kMaxKeypoints; ++k) {
      const Eigen::Vector3d p =
          points.empty() ? Eigen::Vector3d::Zero() : points[std::min<size_t>(k, points.size() - 1)];
      out.block<1, 3>(static_cast<int>(o), 3 * k) = p.transpose();
    }
  }
  return out;
}

}  // namespace gazecast::model
