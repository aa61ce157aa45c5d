#include "gazecast/core/trial.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace gazecast {

Eigen::Vector3d SceneObject::Centre() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : keypoints) sum += p;
  return keypoints.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(keypoints.size()));
}

namespace {

double DistanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double w = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + w * ab)).norm();
}

}  // namespace

double SceneObject::DistanceTo(const Eigen::Vector3d& p) const {
  const size_t n = keypoints.size();
  if (n == 0) return INFINITY;
  if (n == 1) return (p - keypoints[0]).norm();
  if (n == 2) return DistanceToSegment(p, keypoints[0], keypoints[1]);
  Eigen::Vector3d normal = (keypoints[1] - keypoints[0]).cross(keypoints[2] - keypoints[0]);
  double edge_distance = INFINITY;
  bool inside = normal.norm() > 1e-12;
  if (inside) normal.normalize();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d &a = keypoints[i], &b = keypoints[(i + 1) % n];
    edge_distance = std::min(edge_distance, DistanceToSegment(p, a, b));
    // Inside a convex outline, p lies on the same side of every edge.
    if (inside && (b - a).cross(p - a).dot(normal) < 0) inside = false;
  }
  return inside ? std::min(edge_distance, std::abs((p - keypoints[0]).dot(normal))) : edge_distance;
}

int Trial::TargetOf(Side side) const {
  if (hands == HandsUsed::kBoth && target_ids.size() == 2) return target_ids[static_cast<int>(side)];
  return target_ids.front();
}

const SceneObject* Trial::FindObject(int id) const {
  for (const auto& o : objects)
    if (o.id == id) return &o;
  return nullptr;
}

Eigen::Vector3d PalmPosition(const Pose& pose, Side side) {
  const int base = static_cast<int>(side) * kHandDims;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int j : {joint::kWrist, joint::kIndexMcp, joint::kMiddleMcp, joint::kRingMcp, joint::kPinkyMcp})
    sum += pose.segment<3>(base + 3 * j);
  return sum / 5.0;
}

double PalmError(const Pose& a, const Pose& b) {
  double sum = 0;
  for (Side side : {Side::kLeft, Side::kRight}) sum += (PalmPosition(a, side) - PalmPosition(b, side)).norm();
  return sum / 2;
}

const char* ToString(HandsUsed hands) {
  switch (hands) {
    case HandsUsed::kLeft:
      return "left";
    case HandsUsed::kRight:
      return "right";
    case HandsUsed::kBoth:
      return "both";
  }
  return "?";
}

bool ParseHandsUsed(const std::string& text, HandsUsed* hands) {
  if (text == "left")
    *hands = HandsUsed::kLeft;
  else if (text == "right")
    *hands = HandsUsed::kRight;
  else if (text == "both")
    *hands = HandsUsed::kBoth;
  else
    return false;
  return true;
}

bool UsesHand(HandsUsed hands, Side side) {
  return hands == HandsUsed::kBoth || (hands == HandsUsed::kLeft) == (side == Side::kLeft);
}

bool SameFrameRate(double a, double b) {
  return std::abs(a - b) <= 0.01 * std::max(a, b);
}

}  // namespace gazecast
