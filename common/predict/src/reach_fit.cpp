#include "gazecast/predict/reach_fit.hpp"

#include <algorithm>

#include "gazecast/model/kernels.hpp"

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

ReachFit ChosenReachFit() {
  switch (model::kernels::ChosenVectorIsa()) {
    case model::kernels::VectorIsa::kAvx512:
      return FitReachDistancesAvx512;
    case model::kernels::VectorIsa::kAvx2Fma:
      return FitReachDistancesAvx2;
    case model::kernels::VectorIsa::kBaseline:
      break;
  }
  return FitReachDistancesBaseline;
}

void FitReachDistances(const double* distances, size_t frames, double frame_rate, double peak_speed,
                       const ReachCandidate* candidates, size_t count, FittedReach* fits) {
  static const ReachFit chosen = ChosenReachFit();
  chosen(distances, frames, frame_rate, peak_speed, candidates, count, fits);
}

}  // namespace gazecast
