// When a reach under way will end, read from the palm's approach to its goal: the minimum-jerk reach from
// rest (start, duration and starting distance free) whose distance to the goal fits the observed one best.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "gazecast/core/trial.hpp"

namespace gazecast {

// The time (s) from the last of `held` until `hand`'s palm arrives at `goal`, read from the motion observed:
// the minimum-jerk reach from rest (start time, duration and starting distance free) whose distance to the
// goal fits the palm's over the frames best in least squares. With `peak_speed` > 0 the duration also has a
// log-normal prior around that of a reach of the fitted distance at that peak speed, which carries the
// estimate while little of the reach has been seen. Empty when no such reach fits (the palm did not approach
// the goal, or too few frames). Allocates nothing but the distances.
std::optional<double> ObservedTimeLeft(const std::vector<Frame>& held, double frame_rate, Side hand,
                                       const Eigen::Vector3d& goal, double peak_speed = 0);

}  // namespace gazecast
