#include "gazecast/data/synth/reach.hpp"

#include <algorithm>
#include <cmath>

namespace gazecast::synth {
namespace {

double SmoothStep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

}  // namespace

double ReachProgress(double tau, double skew) {
  tau = std::clamp(tau, 0.0, 1.0);
  const double u = tau + skew * tau * (1.0 - tau);
  return u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
}

double ReachPlan::Tau(double t) const {
  return std::clamp((t - onset) / duration, 0.0, 1.0);
}

Eigen::Vector3d ReachPlan::Wrist(double t) const {
  const double s = ReachProgress(Tau(t), skew);
  const Eigen::Vector3d line = end_wrist - start_wrist;
  Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(line);
  if (across.norm() > 1e-9) across.normalize();
  const double bow = 4.0 * s * (1.0 - s);
  return start_wrist + s * line + bow * (lift * Eigen::Vector3d::UnitZ() + sideways * across);
}

HandFrame ReachPlan::Frame(double t) const {
  const double s = ReachProgress(Tau(t), skew);
  const Eigen::Quaterniond from(start_frame), to(end_frame);
  return from.slerp(s, to).toRotationMatrix();
}

HandShape ReachPlan::Shape(double t) const {
  const double tau = Tau(t);
  if (tau <= widest_at) return HandShape::Blend(start_shape, widest_shape, SmoothStep(tau / widest_at));
  return HandShape::Blend(widest_shape, end_shape, SmoothStep((tau - widest_at) / (1.0 - widest_at)));
}

double ReachPlan::PeakSpeed() const {
  constexpr int kSamples = 1000;
  double peak = 0.0;
  const double dt = duration / kSamples;
  for (int i = 0; i < kSamples; ++i) {
    const double t = onset + i * dt;
    peak = std::max(peak, (Wrist(t + dt) - Wrist(t)).norm() / dt);
  }
  return peak;
}

}  // namespace gazecast::synth
