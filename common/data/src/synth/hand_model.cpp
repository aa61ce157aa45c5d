#include "gazecast/data/synth/hand_model.hpp"

#include <cmath>

namespace gazecast::synth {
namespace {

// Buchholz et al. (1992), segment length / hand length.
constexpr double kMetacarpal[4] = {0.463, 0.446, 0.421, 0.414};
constexpr double kPhalanx[4][3] = {
    {0.245, 0.143, 0.097}, {0.266, 0.170, 0.108}, {0.244, 0.165, 0.107}, {0.204, 0.117, 0.093}};
constexpr double kThumb[3] = {0.251, 0.196, 0.158};
constexpr double kThumbCmcOffset = 0.12;

// Hand-frame layout of a right hand: angle of each metacarpal from the finger axis (radial positive),
// the fingers' resting spread, and the palm's arch (MCPs sink toward the palm from index to pinky).
constexpr double kMetacarpalAngle[4] = {0.14, 0.0, -0.13, -0.26};
constexpr double kFingerSpread[4] = {0.08, 0.0, -0.08, -0.18};
constexpr double kMcpArch[4] = {0.0, 0.0, -0.004, -0.008};
constexpr double kThumbCmcAngle = 0.9;
constexpr double kThumbBendAngle = 0.6;

}  // namespace

HandBones HandBones::FromHandLength(double hand_length) {
  HandBones b;
  b.hand_length = hand_length;
  for (int f = 0; f < 4; ++f) {
    b.metacarpal[f] = kMetacarpal[f] * hand_length;
    for (int k = 0; k < 3; ++k) b.phalanx[f][k] = kPhalanx[f][k] * hand_length;
  }
  for (int k = 0; k < 3; ++k) b.thumb[k] = kThumb[k] * hand_length;
  b.thumb_cmc_offset = kThumbCmcOffset * hand_length;
  return b;
}

HandShape HandShape::Blend(const HandShape& a, const HandShape& b, double w) {
  auto mix = [w](double x, double y) { return x + (y - x) * w; };
  HandShape s;
  for (int f = 0; f < 4; ++f)
    for (int k = 0; k < 3; ++k) s.finger_flex[f][k] = mix(a.finger_flex[f][k], b.finger_flex[f][k]);
  s.splay = mix(a.splay, b.splay);
  s.thumb_abduction = mix(a.thumb_abduction, b.thumb_abduction);
  s.thumb_palmar = mix(a.thumb_palmar, b.thumb_palmar);
  for (int k = 0; k < 2; ++k) s.thumb_flex[k] = mix(a.thumb_flex[k], b.thumb_flex[k]);
  return s;
}

HandFrame MakeHandFrame(const Eigen::Vector3d& fingers, const Eigen::Vector3d& thumb_side, Side side) {
  const Eigen::Vector3d x = fingers.normalized();
  // The left hand is built as a mirrored right hand, so its local radial axis points away from its thumb.
  const Eigen::Vector3d radial = side == Side::kRight ? thumb_side : Eigen::Vector3d(-thumb_side);
  const Eigen::Vector3d y = (radial - radial.dot(x) * x).normalized();
  HandFrame frame;
  frame.col(0) = x;
  frame.col(1) = y;
  frame.col(2) = x.cross(y);
  return frame;
}

std::array<Eigen::Vector3d, kJointsPerHand> PoseHand(const HandBones& bones, const HandShape& shape,
                                                     const Eigen::Vector3d& wrist, const HandFrame& frame,
                                                     Side side) {
  std::array<Eigen::Vector3d, kJointsPerHand> local;
  local[joint::kWrist] = Eigen::Vector3d::Zero();
  const Eigen::Vector3d palm_side(0, 0, -1);

  for (int f = 0; f < 4; ++f) {
    const int mcp = joint::kIndexMcp + 4 * f;
    local[mcp] = bones.metacarpal[f] *
                 Eigen::Vector3d(std::cos(kMetacarpalAngle[f]), std::sin(kMetacarpalAngle[f]), 0.0);
    local[mcp].z() += kMcpArch[f] * bones.hand_length / 0.185;
    const double spread = shape.splay * kFingerSpread[f];
    const Eigen::Vector3d forward(std::cos(spread), std::sin(spread), 0.0);
    double flex = 0.0;
    for (int k = 0; k < 3; ++k) {
      flex += shape.finger_flex[f][k];
      local[mcp + k + 1] =
          local[mcp + k] + bones.phalanx[f][k] * (std::cos(flex) * forward + std::sin(flex) * palm_side);
    }
  }

  local[joint::kThumbCmc] =
      bones.thumb_cmc_offset *
      Eigen::Vector3d(std::cos(kThumbCmcAngle), std::sin(kThumbCmcAngle), -0.3).normalized();
  const double a = shape.thumb_abduction, p = shape.thumb_palmar;
  const Eigen::Vector3d metacarpal_dir =
      std::cos(p) * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0) + std::sin(p) * palm_side;
  Eigen::Vector3d bend(0.0, -std::sin(kThumbBendAngle), -std::cos(kThumbBendAngle));
  bend = (bend - bend.dot(metacarpal_dir) * metacarpal_dir).normalized();
  double flex = 0.0;
  for (int k = 0; k < 3; ++k) {
    if (k > 0) flex += shape.thumb_flex[k - 1];
    const Eigen::Vector3d dir = std::cos(flex) * metacarpal_dir + std::sin(flex) * bend;
    local[joint::kThumbCmc + k + 1] = local[joint::kThumbCmc + k] + bones.thumb[k] * dir;
  }

  const Eigen::Vector3d mirror = side == Side::kRight ? Eigen::Vector3d(1, 1, 1) : Eigen::Vector3d(1, -1, 1);
  std::array<Eigen::Vector3d, kJointsPerHand> world;
  for (int j = 0; j < kJointsPerHand; ++j) world[j] = wrist + frame * local[j].cwiseProduct(mirror);
  return world;
}

double GripAperture(const std::array<Eigen::Vector3d, kJointsPerHand>& joints) {
  return (joints[joint::kThumbTip] - joints[joint::kIndexTip]).norm();
}

}  // namespace gazecast::synth
