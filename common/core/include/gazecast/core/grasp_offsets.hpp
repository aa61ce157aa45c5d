// Where a palm comes to rest on the object it grasps, relative to the object's centre, in the reach's own
// frame: along the horizontal direction from the palm to the centre, across it towards the hand's own side
// (the right hand's right, the left hand's left) and up (z). A palm does not stop at an object's centre: it
// sits above a pen, short of a book's near edge, beside a bottle on its own side. The frame turns with the
// reach and mirrors with the hand, so one offset serves both hands under any yaw and shift of the world
// frame.
// Kept per object label; a label not kept falls back to the objects of its shape (key point count), then
// to every object; with nothing kept the palm goes to the centre.
#pragma once

#include <Eigen/Core>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "gazecast/core/trial.hpp"

namespace gazecast {

using GraspOffset = Eigen::Vector3d;  // m: along, across, up

// The axes (columns: along, across, up) of `hand`'s reach from a palm at `palm` towards `centre`. A palm
// right above the centre has no horizontal direction; along and across are then zero.
Eigen::Matrix3d ReachAxes(const Eigen::Vector3d& palm, const Eigen::Vector3d& centre, Side hand);

struct GraspOffsets {
  std::map<std::string, GraspOffset> by_label;
  std::map<int, GraspOffset> by_shape;  // by key point count
  std::optional<GraspOffset> overall;

  bool Empty() const { return by_label.empty() && by_shape.empty() && !overall; }
  bool Knows(const SceneObject* object) const { return object && by_label.count(object->label) > 0; }
  GraspOffset For(const SceneObject& object) const;  // zero when nothing applies
  // Where `hand`'s palm, now at `palm`, comes to rest on `object`.
  Eigen::Vector3d GraspPoint(const SceneObject& object, const Eigen::Vector3d& palm, Side hand) const;
};

// {"by_label": {LABEL: [along, across, up]}, "by_shape": {"<key points>": [...]}, "overall": [...]}
nlohmann::json ToJson(const GraspOffsets& g);
GraspOffsets GraspOffsetsFromJson(const nlohmann::json& j);  // throws on a malformed offset

}  // namespace gazecast
