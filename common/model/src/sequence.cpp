#include "gazecast/model/sequence.hpp"

#include <algorithm>

#include "gazecast/model/config.hpp"

#include "gazecast/core/held_frames.hpp"
#include "gazecast/core/kinematics.hpp"

namespace gazecast::model {

FrameArrays PrepareFrames(const std::vector<Frame>& frames) {
  const int n = static_cast<int>(frames.size());
  const std::vector<Frame> held = HeldLastTracked(frames);
  FrameArrays out{Eigen::MatrixXd(n, kPoseDims), Eigen::MatrixXd(n, 3)};
  for (int t = 0; t < n; ++t) {
    out.poses.row(t) = held[t].joints.transpose();
    out.gaze.row(t) = held[t].gaze.transpose();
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

Eigen::MatrixXf GazeFeatures(const Eigen::MatrixXf& gaze) {
  const int codes = static_cast<int>(gaze.rows()) / kFramesPerCode;
  Eigen::MatrixXf features(codes, 3 * kFramesPerCode);
  for (int c = 0; c < codes; ++c)
    for (int f = 0; f < kFramesPerCode; ++f)
      features.block<1, 3>(c, 3 * f) = gaze.row(c * kFramesPerCode + f);
  return features;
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
