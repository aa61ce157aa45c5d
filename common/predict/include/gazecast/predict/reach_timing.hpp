// When a reach under way will end, read from the palm's approach to its goal: the minimum-jerk reach from
// rest (start, duration and starting distance free) whose distance to the goal fits the observed one best.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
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

// The fit ObservedTimeLeft searches over, exposed for its tests.
struct ReachCandidate {
  double start, duration;  // s, the first frame at 0
};

// A reach from rest fitted to the palm's distance to its goal: it starts at `start`, lasts `duration` and
// starts `distance` away. `cost`: the squared residuals in units of the tracking noise plus the prior's
// penalty on the duration.
struct FittedReach {
  double start = 0, duration = 1, distance = 0, cost = INFINITY;
};

// The fit of one candidate from its least-squares sums over the frames (distance ≈ start distance · share
// of it left): rr of the distances squared, rg of distance times share left, gg of share left squared.
FittedReach FitFromSums(const ReachCandidate& candidate, double rr, double rg, double gg, double peak_speed);

// fits[i]: the best starting distance and the cost for candidates[i]. The prior: a reach of that distance at
// `peak_speed`. Several candidates are fitted side by side in vector registers, each lane taking the steps
// of one candidate fitted alone, so a fit depends neither on its neighbours nor (compiled without FMA
// contraction, as CMake compiles it) on the CPU.
void FitReachDistances(const std::vector<double>& distances, double frame_rate, double peak_speed,
                       const ReachCandidate* candidates, size_t count, FittedReach* fits);

}  // namespace gazecast
