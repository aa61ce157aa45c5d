// The table scene of a synthetic trial: objects with their key points, and where and how each is grasped.
#pragma once

#include <string>
#include <vector>

#include "gazecast/core/rng.hpp"
#include "gazecast/core/trial.hpp"
#include "gazecast/data/synth/grasp.hpp"

namespace gazecast::synth {

enum class ObjectKind { kBottle, kPaper, kBook, kPhone, kPen, kEarphone };

struct PlacedObject {
  SceneObject object;
  ObjectKind kind;
  Eigen::Vector2d footprint_centre;
  double footprint_radius;  // m, no two objects' footprints overlap
  Eigen::Vector3d grasp_point;
  double grasp_width;  // m, between thumb and fingers at contact
  GraspType grasp;
};

const char* Label(ObjectKind kind);

// Table area for object centres, in the world frame of DESIGN.md (z up, table plane z = 0, subject at y = 0).
struct TableArea {
  double x_min = -0.45, x_max = 0.45, y_min = 0.22, y_max = 0.62;
};

// An object of `kind` centred at `centre` with heading `yaw` (rad).
PlacedObject MakeObject(ObjectKind kind, int id, const Eigen::Vector2d& centre, double yaw);

// Places an object of `kind` at a random free spot; `near` limits the spot's distance from a point (the
// hand that will reach it). Returns false if no free spot was found.
bool PlaceRandomly(ObjectKind kind, int id, const TableArea& area, const std::vector<PlacedObject>& others,
                   const Eigen::Vector2d& near, double min_dist, double max_dist, Rng& rng,
                   PlacedObject* out);

}  // namespace gazecast::synth
