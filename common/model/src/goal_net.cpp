#include "gazecast/model/goal_net.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "gazecast/core/kinematics.hpp"

namespace gazecast::model {

namespace {

constexpr int kVelocityFrames = 4;

// Mirrors left to right in the canonical frame (y → −y) when the hand is the left one.
Eigen::Vector3d Mirrored(Side hand, Eigen::Vector3d v) {
  if (hand == Side::kLeft) v.y() = -v.y();
  return v;
}

Eigen::Vector3d Joint(const CanonicalWindow& w, int frame, Side side, int j) {
  return w.poses.row(frame).segment<3>(static_cast<int>(side) * kHandDims + 3 * j).transpose();
}

Eigen::Vector3d Palm(const CanonicalWindow& w, int frame, Side side) {
  return PalmPosition(Pose(w.poses.row(frame).transpose()), side);
}

}  // namespace

GoalQuery MakeGoalQuery(const CanonicalWindow& w, int frames, Side hand, const KeypointRow& keypoints,
                        double frame_rate) {
  GoalQuery q;
  q.hand = hand;
  const int points = static_cast<int>(keypoints.cols()) / 3;
  q.centre.setZero();
  for (int k = 0; k < points; ++k) q.centre += keypoints.segment<3>(3 * k).transpose();
  q.centre /= std::max(1, points);
  const int last = frames - 1, back = std::min(kVelocityFrames, last);
  const Side other = hand == Side::kLeft ? Side::kRight : Side::kLeft;
  const Eigen::Vector3d palm = Palm(w, last, hand);
  // the palm, its velocity, the wrist, index and thumb tips, the first palm, the other palm, gaze; key points
  constexpr size_t kVectors = 8 + kMaxKeypoints;
  std::array<Eigen::Vector3d, kVectors> f;
  size_t filled = 0;
  const auto add = [&](const Eigen::Vector3d& v) { f.at(filled++) = v; };
  add(palm - q.centre);
  add(back > 0 ? Eigen::Vector3d((palm - Palm(w, last - back, hand)) * (frame_rate * kGoalScale / back))
               : Eigen::Vector3d::Zero());
  add(Joint(w, last, hand, joint::kWrist) - palm);
  add(Joint(w, last, hand, joint::kIndexTip) - palm);
  add(Joint(w, last, hand, joint::kThumbTip) - palm);
  add(Palm(w, 0, hand) - q.centre);
  add(Palm(w, last, other) - q.centre);
  for (int k = 0; k < kMaxKeypoints; ++k)
    add(keypoints.segment<3>(3 * std::min(k, points - 1)).transpose() - q.centre);
  Eigen::Vector3d gaze = q.centre;
  for (int t = 0; t <= last; ++t)
    if (w.gaze_valid(t) > 0) gaze = w.gaze.row(t).transpose();
  add(gaze - q.centre);
  if (filled != kVectors) throw std::logic_error("goal query: " + std::to_string(filled) + " vectors");
  int i = 0;
  for (const Eigen::Vector3d& v : f) q.features.segment<3>(3 * i++) = Mirrored(hand, v) / kGoalScale;
  for (int k = 0; k < kMaxKeypoints; ++k) q.features(3 * i + k) = points == k + 1 ? 1.0 : 0.0;
  q.features(kGoalFeatureDims - 1) = frames / 30.0;
  return q;
}

std::optional<GoalQuery> QueryFor(const std::vector<Frame>& frames, const std::vector<SceneObject>& objects,
                                  const CanonicalWindow& w, double frame_rate, int* object) {
  const SceneObject* gazed = GazedObject(frames, objects);
  if (!gazed || frames.size() < 2) return std::nullopt;
  const int index = static_cast<int>(gazed - objects.data());
  if (object) *object = index;
  const Side hand = ReachingHand(frames, gazed->Centre());
  return MakeGoalQuery(w, static_cast<int>(frames.size()), hand, w.objects.row(index), frame_rate);
}

Goal GoalFromOutput(const GoalQuery& q, const Eigen::Matrix<double, 1, kGoalOutputDims>& y) {
  Goal g;
  g.palm = q.centre + Mirrored(q.hand, kGoalScale * y.head<3>().transpose());
  g.seconds = std::exp(std::clamp(y(3), -4.0, 1.0));
  return g;
}

Eigen::Matrix<double, 1, kGoalOutputDims> GoalTarget(const GoalQuery& q, const Eigen::Vector3d& palm,
                                                     double seconds) {
  Eigen::Matrix<double, 1, kGoalOutputDims> y;
  y.head<3>() = Mirrored(q.hand, palm - q.centre).transpose() / kGoalScale;
  y(3) = std::log(std::max(seconds, 1.0 / 60));
  return y;
}

template <class S>
GoalNet<S>::GoalNet(int hidden, uint64_t seed) : hidden_(hidden) {
  Rng rng(seed);
  in_ = Linear<S>(&arena_, "in", kGoalFeatureDims, hidden, rng);
  mid_ = Linear<S>(&arena_, "mid", hidden, hidden, rng);
  out_ = Linear<S>(&arena_, "out", hidden, kGoalOutputDims, rng);
}

template <class S>
Mat<S> GoalNet<S>::Forward(const Mat<S>& x) {
  return out_.Forward(relu_mid_.Forward(mid_.Forward(relu_in_.Forward(in_.Forward(x)))));
}

template <class S>
void GoalNet<S>::Backward(const Mat<S>& dy) {
  in_.Backward(relu_in_.Backward(mid_.Backward(relu_mid_.Backward(out_.Backward(dy)))));
}

template <class S>
Mat<S> GoalNet<S>::Apply(const Mat<S>& x) const {
  Mat<S> y;
  ApplyInto(x, &y);
  return y;
}

template <class S>
void GoalNet<S>::ApplyInto(const Mat<S>& x, Mat<S>* y) const {
  // the hidden layers in matrices of the thread's, reallocated only when the batch changes
  thread_local Mat<S> first, second;
  in_.ApplyInto(x, &first);
  relu_in_.ApplyInPlace(first.data(), static_cast<int>(first.rows()), static_cast<int>(first.cols()));
  mid_.ApplyInto(first, &second);
  relu_mid_.ApplyInPlace(second.data(), static_cast<int>(second.rows()), static_cast<int>(second.cols()));
  out_.ApplyInto(second, y);
}

template class GoalNet<float>;
template class GoalNet<double>;

}  // namespace gazecast::model
