// Reach kinematics: a minimum-jerk transport whose velocity peak comes early (real reaches decelerate
// longer than they accelerate), a grip that opens to its widest at 60-70 % of the reach and closes on the
// object, and a hand orientation that turns from rest to the grasp.
#pragma once

#include <Eigen/Geometry>

#include "gazecast/data/synth/hand_model.hpp"

namespace gazecast::synth {

// Fraction of the path covered at normalised time tau in [0, 1]: the minimum-jerk polynomial
// 10u^3 - 15u^4 + 6u^5 on the warped time u = tau + skew tau (1 - tau); skew in [0, 1) moves the
// velocity peak before tau = 0.5.
double ReachProgress(double tau, double skew);

struct ReachPlan {
  double onset = 0.0;     // s
  double duration = 1.0;  // s
  double skew = 0.3;
  Eigen::Vector3d start_wrist, end_wrist;
  double lift = 0.06;     // m, height of the arc above the straight line
  double sideways = 0.0;  // m, horizontal bow of the path
  HandFrame start_frame, end_frame;
  HandShape start_shape, widest_shape, end_shape;
  double widest_at = 0.65;  // fraction of the reach at which the grip is widest

  double Tau(double t) const;
  Eigen::Vector3d Wrist(double t) const;
  HandFrame Frame(double t) const;
  HandShape Shape(double t) const;
  // Largest wrist speed over the reach, found by sampling.
  double PeakSpeed() const;
};

}  // namespace gazecast::synth
