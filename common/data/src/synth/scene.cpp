#include "gazecast/data/synth/scene.hpp"

#include <cmath>

namespace gazecast::synth {
namespace {

// Corners of a w x l rectangle at height z, centred at c, with its length along heading `yaw`.
std::vector<Eigen::Vector3d> RectangleCorners(const Eigen::Vector2d& c, double yaw, double w, double l,
                                              double z) {
  const Eigen::Vector2d along(-std::sin(yaw), std::cos(yaw)), across(std::cos(yaw), std::sin(yaw));
  std::vector<Eigen::Vector3d> corners;
  for (auto [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    const Eigen::Vector2d p = c + 0.5 * w * a * across + 0.5 * l * b * along;
    corners.emplace_back(p.x(), p.y(), z);
  }
  return corners;
}

// The gap kept between any two objects' footprints, so a glance at one is not a look at another.
constexpr double kClearance = 0.06;

}  // namespace

const char* Label(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::kBottle:
      return "bottle";
    case ObjectKind::kPaper:
      return "paper";
    case ObjectKind::kBook:
      return "book";
    case ObjectKind::kPhone:
      return "phone";
    case ObjectKind::kPen:
      return "pen";
    case ObjectKind::kEarphone:
      return "earphone";
  }
  return "?";
}

PlacedObject MakeObject(ObjectKind kind, int id, const Eigen::Vector2d& centre, double yaw) {
  PlacedObject p;
  p.kind = kind;
  p.object.id = id;
  p.object.label = Label(kind);
  p.footprint_centre = centre;
  const Eigen::Vector2d along(-std::sin(yaw), std::cos(yaw));
  switch (kind) {
    case ObjectKind::kBottle: {
      constexpr double kHeight = 0.22;
      p.object.keypoints = {{centre.x(), centre.y(), 0.0}, {centre.x(), centre.y(), kHeight}};
      p.footprint_radius = 0.04;
      p.grasp_point = {centre.x(), centre.y(), 0.4 * kHeight};
      p.grasp_width = 0.065;
      p.grasp = GraspType::kA;
      break;
    }
    case ObjectKind::kPaper:
      p.object.keypoints = RectangleCorners(centre, yaw, 0.21, 0.297, 0.001);
      p.footprint_radius = 0.18;
      p.grasp_point = {centre.x(), centre.y(), 0.025};
      p.grasp_width = 0.0;
      p.grasp = GraspType::kB;
      break;
    case ObjectKind::kBook:
      p.object.keypoints = RectangleCorners(centre, yaw, 0.15, 0.22, 0.03);
      p.footprint_radius = 0.13;
      {  // pinched at the middle of the edge facing the subject
        const Eigen::Vector2d edge = centre - 0.11 * (along.y() > 0 ? along : Eigen::Vector2d(-along));
        p.grasp_point = {edge.x(), edge.y(), 0.015};
      }
      p.grasp_width = 0.03;
      p.grasp = GraspType::kC;
      break;
    case ObjectKind::kPhone:
      p.object.keypoints = RectangleCorners(centre, yaw, 0.072, 0.15, 0.008);
      p.footprint_radius = 0.085;
      p.grasp_point = {centre.x(), centre.y(), 0.012};
      p.grasp_width = 0.072;
      p.grasp = GraspType::kC;
      break;
    case ObjectKind::kPen: {
      const Eigen::Vector2d tip = centre + 0.07 * along, end = centre - 0.07 * along;
      p.object.keypoints = {{tip.x(), tip.y(), 0.005}, {end.x(), end.y(), 0.005}};
      p.footprint_radius = 0.075;
      p.grasp_point = {centre.x(), centre.y(), 0.008};
      p.grasp_width = 0.01;
      p.grasp = GraspType::kD;
      break;
    }
    case ObjectKind::kEarphone:
      p.object.keypoints = {{centre.x(), centre.y(), 0.012}};
      p.footprint_radius = 0.03;
      p.grasp_point = {centre.x(), centre.y(), 0.014};
      p.grasp_width = 0.018;
      p.grasp = GraspType::kD;
      break;
  }
  return p;
}

bool PlaceRandomly(ObjectKind kind, int id, const TableArea& area, const std::vector<PlacedObject>& others,
                   const Eigen::Vector2d& near, double min_dist, double max_dist, Rng& rng,
                   PlacedObject* out) {
  constexpr int kAttempts = 400;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const Eigen::Vector2d c(rng.Uniform(area.x_min, area.x_max), rng.Uniform(area.y_min, area.y_max));
    const double d = (c - near).norm();
    if (d < min_dist || d > max_dist) continue;
    PlacedObject candidate = MakeObject(kind, id, c, rng.Uniform(-0.6, 0.6));
    bool free = true;
    for (const auto& o : others)
      if ((o.footprint_centre - c).norm() < o.footprint_radius + candidate.footprint_radius + kClearance)
        free = false;
    if (!free) continue;
    *out = candidate;
    return true;
  }
  return false;
}

}  // namespace gazecast::synth
