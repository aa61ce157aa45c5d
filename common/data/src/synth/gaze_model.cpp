#include "gazecast/data/synth/gaze_model.hpp"

#include <algorithm>
#include <cmath>

namespace gazecast::synth {
namespace {

constexpr double kDegree = M_PI / 180.0;
constexpr double kRelativeDepthError = 0.02;  // of the viewing distance, per fixation
constexpr double kDepthJitter = 0.005;        // m, per sample

// Two unit vectors perpendicular to the line of sight.
void SightBasis(const Eigen::Vector3d& sight, Eigen::Vector3d* u, Eigen::Vector3d* v) {
  *u = sight.cross(Eigen::Vector3d::UnitZ());
  if (u->norm() < 1e-6) *u = Eigen::Vector3d::UnitX();
  u->normalize();
  *v = sight.cross(*u).normalized();
}

// The point the tracker reports for a fixation on `target`: the angular error rotates the line of sight,
// the depth error moves the point along it.
Eigen::Vector3d Perceived(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                          const Eigen::Vector2d& angle, double depth_error) {
  const Eigen::Vector3d ray = target - eye;
  const double distance = ray.norm();
  Eigen::Vector3d u, v;
  SightBasis(ray / distance, &u, &v);
  const Eigen::Vector3d direction =
      (ray / distance + std::tan(angle.x()) * u + std::tan(angle.y()) * v).normalized();
  return eye + (distance + depth_error) * direction;
}

}  // namespace

void RenderGaze(const std::vector<Fixation>& scan_path, const Subject& subject, Rng& rng,
                std::vector<Frame>* frames) {
  const double heading = rng.Uniform(0.0, 2.0 * M_PI);
  const Eigen::Vector2d bias =
      subject.tracker_error_deg * kDegree * Eigen::Vector2d(std::cos(heading), std::sin(heading));

  // Each fixation's reported centre: the trial's bias plus a small per-fixation variation.
  std::vector<Eigen::Vector3d> centres;
  for (const auto& f : scan_path) {
    const Eigen::Vector2d angle = bias + Eigen::Vector2d(rng.Normal(0, 0.3), rng.Normal(0, 0.3)) * kDegree;
    const double depth_error = rng.Normal(0.0, kRelativeDepthError * (f.point - subject.eye).norm());
    centres.push_back(Perceived(subject.eye, f.point, angle, depth_error));
  }

  const double frame_period = frames->size() > 1 ? (*frames)[1].t - (*frames)[0].t : 1.0 / 30.0;
  int blink_frames_left = 0;
  for (auto& frame : *frames) {
    if (blink_frames_left == 0 && rng.Chance(subject.habits.blinks_per_second * frame_period))
      blink_frames_left = rng.Int(3, 5);
    if (blink_frames_left > 0) {
      --blink_frames_left;
      frame.gaze_valid = false;
      frame.gaze.setZero();
      continue;
    }
    size_t i = 0;
    while (i + 1 < scan_path.size() && scan_path[i + 1].start <= frame.t) ++i;
    Eigen::Vector3d centre = centres[i];
    const double into = frame.t - scan_path[i].start;
    if (i > 0 && into < kSaccadeDuration) {
      const double w = into / kSaccadeDuration;
      centre = (1.0 - w) * centres[i - 1] + w * centres[i];
    }
    const Eigen::Vector2d jitter =
        Eigen::Vector2d(rng.Normal(), rng.Normal()) * subject.fixation_jitter_deg * kDegree;
    frame.gaze = Perceived(subject.eye, centre, jitter, rng.Normal(0.0, kDepthJitter));
    frame.gaze_valid = true;
  }
}

}  // namespace gazecast::synth
