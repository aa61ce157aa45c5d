// A kinematic hand: segment lengths from Buchholz, Armstrong & Goldstein (1992) as fractions of hand
// length, and a shape (joint angles) that gives the 21 MediaPipe joints for a wrist pose.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "gazecast/core/trial.hpp"

namespace gazecast::synth {

// Bone lengths of one hand, fixed for a subject.
struct HandBones {
  double hand_length = 0.185;                      // m, wrist crease to middle fingertip
  std::array<double, 4> metacarpal{};              // wrist to MCP, index..pinky
  std::array<std::array<double, 3>, 4> phalanx{};  // proximal, middle, distal, index..pinky
  std::array<double, 3> thumb{};                   // CMC-MCP, MCP-IP, IP-tip
  double thumb_cmc_offset = 0.0;                   // wrist to thumb CMC

  static HandBones FromHandLength(double hand_length);
};

// Joint angles in radians. Flexion bends toward the palm.
struct HandShape {
  std::array<std::array<double, 3>, 4> finger_flex{};  // MCP, PIP, DIP, index..pinky
  double splay = 1.0;                                  // scale of the fingers' spread
  double thumb_abduction = 0.6;                        // away from the index, in the palm plane
  double thumb_palmar = 0.35;                          // out of the palm plane, toward the palm side
  std::array<double, 2> thumb_flex{};                  // MCP, IP

  static HandShape Blend(const HandShape& a, const HandShape& b, double w);
};

// Hand orientation: columns are the finger direction, the radial (thumb-side, for a right hand) direction,
// and the dorsal normal, in world coordinates.
using HandFrame = Eigen::Matrix3d;

// Orientation with fingers along `fingers` and the thumb pointing to `thumb_side`, for either hand.
HandFrame MakeHandFrame(const Eigen::Vector3d& fingers, const Eigen::Vector3d& thumb_side, Side side);

// The 21 joints (MediaPipe order) in world coordinates.
std::array<Eigen::Vector3d, kJointsPerHand> PoseHand(const HandBones& bones, const HandShape& shape,
                                                     const Eigen::Vector3d& wrist, const HandFrame& frame,
                                                     Side side);

// Thumb tip to index tip distance.
double GripAperture(const std::array<Eigen::Vector3d, kJointsPerHand>& joints);

}  // namespace gazecast::synth
