#include "gazecast/predict/reach_timing.hpp"

#include <algorithm>
#include <array>

#include "gazecast/core/kinematics.hpp"

namespace gazecast {

namespace {

constexpr double kTrackingNoise = 0.003;  // m per frame, the residuals' scale
constexpr double kPriorSpread = 0.35;     // the prior duration's standard deviation, in log units

constexpr int kFitFrames = 4;            // fewer observed frames say nothing of the profile
constexpr double kShortestReach = 0.25;  // s
constexpr double kLongestReach = 3.0;    // s
constexpr double kEarliestStart = -0.6;  // s before the first frame: the onset's detection lags the motion
constexpr double kApproach = 0.005;      // m the palm must have closed on the goal

// A coarse grid of starts and (logarithmically spaced) durations, then finer grids around the best.
constexpr int kStarts = 12, kDurations = 18, kLevels = 6, kReach = 3;
constexpr size_t kMostCandidates =
    std::max((kStarts + 1) * (kDurations + 1), (2 * kReach + 1) * (2 * kReach + 1));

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
  using Pair = double __attribute__((vector_size(2 * sizeof(double))));  // one SSE2 register
  constexpr size_t kPairs = 4, kLanes = 2 * kPairs;
  const Pair zero = {}, one = zero + 1;
  double rr = 0;
  for (double d : distances) rr += d * d;
  for (size_t first = 0; first < count; first += kLanes) {
    const size_t lanes = std::min(kLanes, count - first);
    Pair start[kPairs], duration[kPairs], rg[kPairs] = {}, gg[kPairs] = {};
    for (size_t l = 0; l < kLanes; ++l) {  // unused lanes repeat the last candidate
      const ReachCandidate& c = candidates[first + std::min(l, lanes - 1)];
      start[l / 2][l % 2] = c.start, duration[l / 2][l % 2] = c.duration;
    }
    for (size_t i = 0; i < distances.size(); ++i) {
      const double t = i / frame_rate;
      for (size_t p = 0; p < kPairs; ++p) {
        Pair u = (t - start[p]) / duration[p];  // the reach's phase, clamped to [0, 1] as std::clamp does
        u = u < zero ? zero : u;
        u = one < u ? one : u;
        const Pair left =
            1 - u * u * u * (10 - 15 * u + 6 * u * u);  // of the distance: 1 − minimum-jerk share
        rg[p] += distances[i] * left, gg[p] += left * left;
      }
    }
    for (size_t l = 0; l < lanes; ++l)
      fits[first + l] =
          FitFromSums(candidates[first + l], rr, rg[l / 2][l % 2], gg[l / 2][l % 2], peak_speed);
  }
}

std::optional<double> ObservedTimeLeft(const std::vector<Frame>& held, double frame_rate, Side hand,
                                       const Eigen::Vector3d& goal, double peak_speed) {
  const int n = static_cast<int>(held.size());
  if (n < kFitFrames) return std::nullopt;
  std::vector<double> distances;
  distances.reserve(held.size());
  for (const Frame& f : held) distances.push_back((goal - PalmPosition(f.joints, hand)).norm());
  if (distances.front() - distances.back() < kApproach) return std::nullopt;
  const double last = (n - 1) / frame_rate;
  std::array<ReachCandidate, kMostCandidates> candidates;
  std::array<FittedReach, kMostCandidates> fits;
  size_t count = 0;
  FittedReach best;
  const auto keep_best = [&] {
    FitReachDistances(distances, frame_rate, peak_speed, candidates.data(), count, fits.data());
    for (size_t i = 0; i < count; ++i)
      if (fits[i].cost < best.cost) best = fits[i];
    count = 0;
  };
  double start_step = (last - kEarliestStart) / kStarts,
         log_step = std::log(kLongestReach / kShortestReach) / kDurations;
  for (int a = 0; a <= kStarts; ++a)
    for (int b = 0; b <= kDurations; ++b)
      candidates[count++] = {kEarliestStart + a * start_step, kShortestReach * std::exp(b * log_step)};
  keep_best();
  for (int level = 0; level < kLevels; ++level) {
    start_step /= 2, log_step /= 2;
    const FittedReach centre = best;
    for (int a = -kReach; a <= kReach; ++a)
      for (int b = -kReach; b <= kReach; ++b)
        candidates[count++] = {
            std::clamp(centre.start + a * start_step, kEarliestStart, last),
            std::clamp(centre.duration * std::exp(b * log_step), kShortestReach, kLongestReach)};
    keep_best();
  }
  if (best.distance <= 0) return std::nullopt;
  return std::max(0.0, best.start + best.duration - last);
}

}  // namespace gazecast
