// The body of one FitReachDistances variant: included by a file that names it (GAZECAST_FIT) and sets its
// vector width (GAZECAST_FIT_BYTES), compiled with that variant's instruction-set flags and without FMA
// contraction. Every width fits 8 candidates per pass over the frames, each lane taking the same steps. It
// calls no inline function of a header: a copy compiled here with wider instructions could be the one the
// linker keeps for every caller.
#ifndef GAZECAST_FIT
#error "define GAZECAST_FIT and GAZECAST_FIT_BYTES before including reach_fit_lanes.inc"
#endif
#include "gazecast/predict/reach_fit.hpp"

namespace gazecast {

void GAZECAST_FIT(const double* distances, size_t frames, double frame_rate, double peak_speed,
                  const ReachCandidate* candidates, size_t count, FittedReach* fits) {
  using Lanes = double __attribute__((vector_size(GAZECAST_FIT_BYTES)));
  constexpr size_t kWidth = GAZECAST_FIT_BYTES / sizeof(double), kPass = 8, kVectors = kPass / kWidth;
  static_assert(kPass % kWidth == 0, "a pass fills whole vectors");
  const Lanes zero = {}, one = zero + 1;
  double rr = 0;  // least squares of distance ≈ start distance · share of it left
  for (size_t i = 0; i < frames; ++i) rr += distances[i] * distances[i];
  for (size_t first = 0; first < count; first += kPass) {
    const size_t lanes = count - first < kPass ? count - first : kPass;
    double pass_starts[kPass], pass_durations[kPass];
    for (size_t l = 0; l < kPass; ++l) {  // unused lanes repeat the last candidate
      const ReachCandidate& c = candidates[first + (l < lanes ? l : lanes - 1)];
      pass_starts[l] = c.start, pass_durations[l] = c.duration;
    }
    Lanes start[kVectors], duration[kVectors], rg[kVectors] = {}, gg[kVectors] = {};
    __builtin_memcpy(start, pass_starts, sizeof start);
    __builtin_memcpy(duration, pass_durations, sizeof duration);
    for (size_t i = 0; i < frames; ++i) {
      const double t = i / frame_rate;
      for (size_t p = 0; p < kVectors; ++p) {
        Lanes u = (t - start[p]) / duration[p];  // the reach's phase, clamped to [0, 1] as std::clamp does
        u = u < zero ? zero : u;
        u = one < u ? one : u;
        const Lanes left =
            1 - u * u * u * (10 - 15 * u + 6 * u * u);  // of the distance: 1 − minimum-jerk share
        rg[p] += distances[i] * left, gg[p] += left * left;
      }
    }
    for (size_t l = 0; l < lanes; ++l)
      fits[first + l] = FitFromSums(candidates[first + l], rr, rg[l / kWidth][l % kWidth],
                                    gg[l / kWidth][l % kWidth], peak_speed);
  }
}

}  // namespace gazecast

#undef GAZECAST_FIT
#undef GAZECAST_FIT_BYTES
