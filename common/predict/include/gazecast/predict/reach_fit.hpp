// The least-squares fit ObservedTimeLeft (reach_timing.hpp) searches over: a minimum-jerk reach from rest,
// of a candidate start and duration, to the palm's distances from its goal. Its variants for wider vectors
// are compiled with other instruction sets and must emit no inline function a baseline caller could be
// linked to: they include this header only, and use nothing from it but its declarations.
#pragma once

#include <cmath>
#include <cstddef>

namespace gazecast {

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

// fits[i]: the best starting distance and the cost for candidates[i], from the palm's distances to its goal
// at `frames` frames. The prior: a reach of that distance at `peak_speed`. Eight candidates are fitted side
// by side in vector registers, each lane taking the steps of one candidate fitted alone in the same order,
// compiled without FMA contraction: on a machine every variant gives the same fits to the bit, whatever its
// neighbours in the lanes.
using ReachFit = void (*)(const double* distances, size_t frames, double frame_rate, double peak_speed,
                          const ReachCandidate* candidates, size_t count, FittedReach* fits);

// The variant for the vector instructions the networks' kernels use (model::kernels::ChosenVectorIsa).
ReachFit ChosenReachFit();
void FitReachDistances(const double* distances, size_t frames, double frame_rate, double peak_speed,
                       const ReachCandidate* candidates, size_t count, FittedReach* fits);

// The variants themselves (SSE2, AVX2, AVX-512), each only to be called where the CPU has its instructions.
void FitReachDistancesBaseline(const double* distances, size_t frames, double frame_rate, double peak_speed,
                               const ReachCandidate* candidates, size_t count, FittedReach* fits);
void FitReachDistancesAvx2(const double* distances, size_t frames, double frame_rate, double peak_speed,
                           const ReachCandidate* candidates, size_t count, FittedReach* fits);
void FitReachDistancesAvx512(const double* distances, size_t frames, double frame_rate, double peak_speed,
                             const ReachCandidate* candidates, size_t count, FittedReach* fits);

}  // namespace gazecast
