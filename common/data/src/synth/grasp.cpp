#include "gazecast/data/synth/grasp.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace gazecast::synth {
namespace {

HandShape MakeShape(std::array<std::array<double, 3>, 4> flex, double splay, double abduction, double palmar,
                    std::array<double, 2> thumb_flex) {
  HandShape s;
  s.finger_flex = flex;
  s.splay = splay;
  s.thumb_abduction = abduction;
  s.thumb_palmar = palmar;
  s.thumb_flex = thumb_flex;
  return s;
}

HandShape FlatShape() {
  return MakeShape({{{0.05, 0.1, 0.05}, {0.05, 0.1, 0.05}, {0.05, 0.1, 0.05}, {0.05, 0.1, 0.05}}}, 1.1, 0.5,
                   0.2, {0.05, 0.05});
}

HandShape FullyOpenShape() {
  return MakeShape({{{-0.05, 0.05, 0.05}, {-0.05, 0.05, 0.05}, {-0.05, 0.05, 0.05}, {-0.05, 0.05, 0.05}}},
                   1.4, 1.1, 0.3, {0.0, 0.0});
}

// The loosest and tightest version of each grasp; the grasp of a given width lies between them.
void GraspRange(GraspType type, HandShape* loose, HandShape* tight) {
  switch (type) {
    case GraspType::kA:
      *loose = MakeShape({{{0.3, 0.4, 0.2}, {0.3, 0.4, 0.2}, {0.35, 0.45, 0.2}, {0.35, 0.45, 0.2}}}, 1.0, 1.0,
                         0.5, {0.1, 0.1});
      *tight = MakeShape({{{0.8, 1.0, 0.6}, {0.8, 1.0, 0.6}, {0.85, 1.0, 0.6}, {0.9, 1.0, 0.6}}}, 0.8, 0.5,
                         0.7, {0.4, 0.4});
      return;
    case GraspType::kB:
      *loose = *tight = FlatShape();
      return;
    case GraspType::kC:
      *loose = MakeShape({{{0.3, 0.3, 0.15}, {0.35, 0.35, 0.15}, {0.4, 0.4, 0.2}, {0.45, 0.45, 0.2}}}, 1.1,
                         0.9, 0.3, {0.1, 0.1});
      *tight = MakeShape({{{0.6, 0.7, 0.35}, {0.65, 0.75, 0.4}, {0.7, 0.8, 0.45}, {0.75, 0.85, 0.45}}}, 0.9,
                         0.2, 0.35, {0.4, 0.4});
      return;
    case GraspType::kD:
      *loose = MakeShape({{{0.4, 0.5, 0.25}, {0.45, 0.55, 0.3}, {0.7, 0.9, 0.5}, {0.8, 1.0, 0.5}}}, 1.0, 0.6,
                         0.3, {0.3, 0.3});
      *tight = MakeShape({{{0.6, 0.7, 0.35}, {0.7, 0.8, 0.4}, {0.9, 1.1, 0.6}, {1.0, 1.2, 0.6}}}, 0.9, 0.2,
                         0.35, {0.4, 0.4});
      return;
  }
}

double ApertureOf(const HandShape& shape, const HandBones& bones) {
  return GripAperture(
      PoseHand(bones, shape, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), Side::kRight));
}

// The blend of a and b whose grip aperture is nearest `aperture`, searched on a grid (the aperture need
// not be monotonic in the blend weight).
HandShape BlendToAperture(const HandShape& a, const HandShape& b, double aperture, const HandBones& bones) {
  constexpr int kSteps = 40;
  double best_error = INFINITY, best_w = 0.0;
  for (int i = 0; i <= kSteps; ++i) {
    const double w = static_cast<double>(i) / kSteps;
    const double error = std::abs(ApertureOf(HandShape::Blend(a, b, w), bones) - aperture);
    if (error < best_error) best_error = error, best_w = w;
  }
  return HandShape::Blend(a, b, best_w);
}

Eigen::Vector3d RotateAboutZ(const Eigen::Vector3d& v, double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()) * v;
}

}  // namespace

HandShape RestShape() {
  return MakeShape({{{0.05, 0.15, 0.1}, {0.06, 0.16, 0.1}, {0.07, 0.17, 0.12}, {0.08, 0.18, 0.12}}}, 0.9, 0.1,
                   0.1, {0.1, 0.1});
}

HandShape GraspShape(GraspType type, double width, const HandBones& bones) {
  HandShape loose, tight;
  GraspRange(type, &loose, &tight);
  if (type == GraspType::kB) return loose;
  return BlendToAperture(loose, tight, width, bones);
}

HandShape MaxApertureShape(double max_aperture, const HandBones& bones) {
  return BlendToAperture(RestShape(), FullyOpenShape(), max_aperture, bones);
}

HandFrame GraspFrame(GraspType type, const Eigen::Vector3d& approach, Side side, Rng& rng) {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  // Medial is toward the body's midline: +x for the left hand, -x for the right; rotations toward it
  // are positive about z for the right hand.
  const double medial = side == Side::kRight ? 1.0 : -1.0;
  switch (type) {
    case GraspType::kA: {
      const Eigen::Vector3d fingers = RotateAboutZ(approach, medial * rng.Uniform(0.6, 0.9));
      return MakeHandFrame(fingers, up, side);
    }
    case GraspType::kB: {
      const Eigen::Vector3d fingers = RotateAboutZ(approach, medial * rng.Uniform(0.0, 0.3));
      return MakeHandFrame(fingers, RotateAboutZ(fingers, medial * M_PI / 2), side);
    }
    case GraspType::kC:
    case GraspType::kD: {
      const double pitch = type == GraspType::kC ? rng.Uniform(0.3, 0.5) : rng.Uniform(0.7, 1.0);
      const Eigen::Vector3d heading = RotateAboutZ(approach, medial * rng.Uniform(0.0, 0.3));
      const Eigen::Vector3d fingers = std::cos(pitch) * heading - std::sin(pitch) * up;
      const Eigen::Vector3d thumb = RotateAboutZ(heading, medial * M_PI / 2) + 0.3 * up;
      return MakeHandFrame(fingers, thumb, side);
    }
  }
  return HandFrame::Identity();
}

HandFrame RestFrame(Side side, double inward_angle) {
  const double medial = side == Side::kRight ? 1.0 : -1.0;
  const Eigen::Vector3d heading = RotateAboutZ(Eigen::Vector3d::UnitY(), medial * inward_angle);
  // Palm down, fingers sloping to the table from a slightly raised wrist.
  constexpr double kFingerSlope = 0.1;
  const Eigen::Vector3d fingers =
      std::cos(kFingerSlope) * heading - std::sin(kFingerSlope) * Eigen::Vector3d::UnitZ();
  return MakeHandFrame(fingers, RotateAboutZ(heading, medial * M_PI / 2), side);
}

Eigen::Vector3d GraspCentre(GraspType type, const std::array<Eigen::Vector3d, kJointsPerHand>& joints) {
  const Eigen::Vector3d palm = (joints[joint::kWrist] + joints[joint::kIndexMcp] + joints[joint::kMiddleMcp] +
                                joints[joint::kRingMcp] + joints[joint::kPinkyMcp]) /
                               5.0;
  switch (type) {
    case GraspType::kA:
      return (palm + joints[joint::kThumbTip] + joints[12]) / 3.0;
    case GraspType::kB:
      return palm;
    case GraspType::kC:
    case GraspType::kD:
      return 0.5 * (joints[joint::kThumbTip] + joints[joint::kIndexTip]);
  }
  return palm;
}

}  // namespace gazecast::synth
