#include "gazecast/core/grasp_offsets.hpp"

#include <stdexcept>

namespace gazecast {

namespace {

constexpr double kLevelReach = 1e-6;  // m: a horizontal distance below this has no direction

nlohmann::json OffsetJson(const GraspOffset& o) {
  return {o.x(), o.y(), o.z()};
}

GraspOffset OffsetFromJson(const nlohmann::json& j) {
  if (!j.is_array() || j.size() != 3)
    throw std::invalid_argument("grasp offset: expected [along, across, up]");
  GraspOffset o(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
  if (!o.allFinite()) throw std::invalid_argument("grasp offset: not finite");
  return o;
}

}  // namespace

Eigen::Matrix3d ReachAxes(const Eigen::Vector3d& palm, const Eigen::Vector3d& centre, Side hand) {
  Eigen::Vector3d along(centre.x() - palm.x(), centre.y() - palm.y(), 0);
  const double level = along.norm();
  along = level > kLevelReach ? Eigen::Vector3d(along / level) : Eigen::Vector3d::Zero();
  const double outward = hand == Side::kRight ? 1 : -1;  // the reach's right is (along.y, -along.x)
  Eigen::Matrix3d axes;
  axes.col(0) = along;
  axes.col(1) = outward * Eigen::Vector3d(along.y(), -along.x(), 0);
  axes.col(2) = Eigen::Vector3d::UnitZ();
  return axes;
}

GraspOffset GraspOffsets::For(const SceneObject& object) const {
  if (const auto label = by_label.find(object.label); label != by_label.end()) return label->second;
  if (const auto shape = by_shape.find(static_cast<int>(object.keypoints.size())); shape != by_shape.end())
    return shape->second;
  return overall.value_or(GraspOffset::Zero());
}

Eigen::Vector3d GraspOffsets::GraspPoint(const SceneObject& object, const Eigen::Vector3d& palm,
                                         Side hand) const {
  const Eigen::Vector3d centre = object.Centre();
  return centre + ReachAxes(palm, centre, hand) * For(object);
}

nlohmann::json ToJson(const GraspOffsets& g) {
  nlohmann::json labels = nlohmann::json::object(), shapes = nlohmann::json::object();
  for (const auto& [label, o] : g.by_label) labels[label] = OffsetJson(o);
  for (const auto& [keypoints, o] : g.by_shape) shapes[std::to_string(keypoints)] = OffsetJson(o);
  nlohmann::json j = {{"by_label", labels}, {"by_shape", shapes}};
  if (g.overall) j["overall"] = OffsetJson(*g.overall);
  return j;
}

GraspOffsets GraspOffsetsFromJson(const nlohmann::json& j) {
  GraspOffsets g;
  const nlohmann::json labels = j.value("by_label", nlohmann::json::object()),
                       shapes = j.value("by_shape", nlohmann::json::object());
  for (const auto& [label, o] : labels.items()) g.by_label[label] = OffsetFromJson(o);
  for (const auto& [keypoints, o] : shapes.items()) g.by_shape[std::stoi(keypoints)] = OffsetFromJson(o);
  if (j.contains("overall")) g.overall = OffsetFromJson(j.at("overall"));
  return g;
}

}  // namespace gazecast
