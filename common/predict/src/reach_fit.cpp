#include "gazecast/predict/reach_fit.hpp"

#include <algorithm>
#include <string>

#include "gazecast/model/kernels.hpp"

#define GAZECAST_FIT FitReachDistancesBaseline
#define GAZECAST_FIT_BYTES 16
#include "reach_fit_lanes.inc"

namespace gazecast {

namespace {

constexpr double kTrackingNoise = 0.003;  // m per frame, the residuals' scale
constexpr double kPriorSpread = 0.35;     // the prior duration's standard deviation, in log units

}  // namespace

FittedReach FitFromSums(const ReachCandidate& candidate, double rr, double rg, double gg, double peak_speed) {
  FittedReach fit{candidate.start, candidate.duration, gg > 0 ? rg / gg : 0, 0};
  fit.cost = std::max(0.0, rr - fit.distance * rg) / (kTrackingNoise * kTrackingNoise);
  if (peak_speed > 0 && fit.distance > 0)
    fit.cost += std::pow(std::log(fit.duration * peak_speed / (1.875 * fit.distance)) / kPriorSpread, 2);
  return fit;
}

void FitReachDistances(const std::vector<double>& distances, double frame_rate, double peak_speed,
                       const ReachCandidate* candidates, size_t count, FittedReach* fits) {
  using Fit = void (*)(const double*, size_t, double, double, const ReachCandidate*, size_t, FittedReach*);
  static const Fit chosen = [] {  // as the networks' kernels are chosen, $GAZECAST_KERNELS included
    const std::string set = model::kernels::InstructionSet();
    return set == "avx512f"    ? FitReachDistancesAvx512
           : set == "avx2+fma" ? FitReachDistancesAvx2
                               : FitReachDistancesBaseline;
  }();
  chosen(distances.data(), distances.size(), frame_rate, peak_speed, candidates, count, fits);
}

}  // namespace gazecast
