#include "gazecast/core/canonical_frame.hpp"

#include <algorithm>
#include <cmath>

namespace gazecast {
namespace {

constexpr double kMinHeadingDistance = 0.01;  // m: a direction from closer than this is not trusted

bool Direction(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double* angle) {
  const Eigen::Vector2d d = to - from;
  if (d.norm() < kMinHeadingDistance) return false;
  *angle = std::atan2(d.y(), d.x());
  return true;
}

}  // namespace

CanonicalFrame::CanonicalFrame(const Eigen::Vector2d& origin, double heading, double table_z)
    : origin_(origin),
      heading_(heading),
      cos_(std::cos(heading)),
      sin_(std::sin(heading)),
      table_z_(table_z) {}

CanonicalFrame CanonicalFrame::Of(const std::vector<Frame>& held, const std::vector<SceneObject>& objects) {
  bool seen[2] = {false, false};
  for (const Frame& f : held)
    for (Side side : {Side::kLeft, Side::kRight}) seen[static_cast<int>(side)] |= f.Tracked(side);
  Eigen::Vector2d wrist[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  int hands = 0;
  if (!held.empty())
    for (Side side : {Side::kLeft, Side::kRight})
      if (seen[static_cast<int>(side)]) {
        wrist[static_cast<int>(side)] = held.front().Joint(side, joint::kWrist).head<2>();
        origin += wrist[static_cast<int>(side)];
        ++hands;
      }
  if (hands > 0) origin /= hands;

  double heading = 0.0, table_z = objects.empty() ? 0.0 : INFINITY;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const SceneObject& o : objects) {
    centroid += o.Centre().head<2>();
    for (const Eigen::Vector3d& k : o.keypoints) table_z = std::min(table_z, k.z());
  }
  if (!std::isfinite(table_z)) table_z = 0.0;  // objects without key points
  if (!objects.empty() && Direction(origin, centroid / static_cast<double>(objects.size()), &heading))
    return {origin, heading, table_z};
  Eigen::Vector2d gaze = Eigen::Vector2d::Zero();
  int valid = 0;
  for (const Frame& f : held)
    if (f.gaze_valid) gaze += f.gaze.head<2>(), ++valid;
  if (valid > 0 && Direction(origin, gaze / valid, &heading)) return {origin, heading, table_z};
  if (hands == 2 && Direction(wrist[0], wrist[1], &heading)) return {origin, heading + M_PI / 2, table_z};
  return {origin, 0.0, table_z};
}

Eigen::Vector3d CanonicalFrame::ToCanonical(const Eigen::Vector3d& p) const {
  const double x = p.x() - origin_.x(), y = p.y() - origin_.y();
  return {cos_ * x + sin_ * y, -sin_ * x + cos_ * y, p.z() - table_z_};
}

Eigen::Vector3d CanonicalFrame::ToWorld(const Eigen::Vector3d& c) const {
  return {cos_ * c.x() - sin_ * c.y() + origin_.x(), sin_ * c.x() + cos_ * c.y() + origin_.y(),
          c.z() + table_z_};
}

Pose CanonicalFrame::ToCanonical(const Pose& world) const {
  Pose out;
  for (int j = 0; j < 2 * kJointsPerHand; ++j)
    out.segment<3>(3 * j) = ToCanonical(Eigen::Vector3d(world.segment<3>(3 * j)));
  return out;
}

Pose CanonicalFrame::ToWorld(const Pose& canonical) const {
  Pose out;
  for (int j = 0; j < 2 * kJointsPerHand; ++j)
    out.segment<3>(3 * j) = ToWorld(Eigen::Vector3d(canonical.segment<3>(3 * j)));
  return out;
}

}  // namespace gazecast
