#include "gazecast/predict/reach_timing.hpp"

#include <algorithm>
#include <array>

#include "gazecast/core/kinematics.hpp"
#include "gazecast/predict/reach_fit.hpp"

namespace gazecast {

namespace {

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

std::optional<double> ObservedTimeLeft(const std::vector<Frame>& held, double frame_rate, Side hand,
                                       const Eigen::Vector3d& goal, double peak_speed) {
  const int n = static_cast<int>(held.size());
  if (n < kFitFrames) return std::nullopt;
  thread_local std::vector<double> distances;  // read only in this call; its capacity is kept for the next
  distances.clear();
  for (const Frame& f : held) distances.push_back((goal - PalmPosition(f.joints, hand)).norm());
  if (distances.front() - distances.back() < kApproach) return std::nullopt;
  const double last = (n - 1) / frame_rate;
  std::array<ReachCandidate, kMostCandidates> candidates;
  std::array<FittedReach, kMostCandidates> fits;
  size_t count = 0;
  FittedReach best;
  const auto keep_best = [&] {
    FitReachDistances(distances.data(), distances.size(), frame_rate, peak_speed, candidates.data(), count,
                      fits.data());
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
