// The frame a learned model sees, so that its forecast does not depend on where the world origin is or
// which way the world axes point (any yaw about z, any shift in x, y and z): the origin is the midpoint of
// the wrists (of the hands tracked) at the input's first frame, at the height of the lowest object key point
// (the table the objects stand on; the world's z = 0 without objects); the x axis points from there toward
// the centroid of the objects' centres; z stays up. Without objects, x points toward the mean valid
// gaze point; without that too, perpendicular to the line from the left wrist to the right one, away from
// the person; with a single hand and nothing else, along the world's x axis. Not invariant: a z shift
// without objects, and a yaw with a single hand and nothing else.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "gazecast/core/trial.hpp"

namespace gazecast {

class CanonicalFrame {
 public:
  CanonicalFrame() = default;
  CanonicalFrame(const Eigen::Vector2d& origin, double heading, double table_z);
  // From frames whose untracked hands hold their last tracked pose (HoldLastTracked).
  static CanonicalFrame Of(const std::vector<Frame>& held_frames, const std::vector<SceneObject>& objects);

  Eigen::Vector3d ToCanonical(const Eigen::Vector3d& world) const;
  Eigen::Vector3d ToWorld(const Eigen::Vector3d& canonical) const;
  Pose ToCanonical(const Pose& world) const;
  Pose ToWorld(const Pose& canonical) const;

  const Eigen::Vector2d& Origin() const { return origin_; }
  double Heading() const { return heading_; }  // rad, the canonical x axis in the world, from world x
  double TableZ() const { return table_z_; }   // m, the world z of canonical z = 0

 private:
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double heading_ = 0.0, cos_ = 1.0, sin_ = 0.0, table_z_ = 0.0;
};

}  // namespace gazecast
