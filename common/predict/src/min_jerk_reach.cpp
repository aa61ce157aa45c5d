#include "gazecast/predict/min_jerk_reach.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gazecast/core/held_frames.hpp"
#include "gazecast/core/kinematics.hpp"

namespace gazecast {

namespace {

constexpr int kVelocityFrames = 4;

// Palm position along x(t) = p0 + v0 t + b3 u³ + b4 u⁴ + b5 u⁵, u = t / T, with x(T) = goal and zero
// velocity and acceleration at T (and zero acceleration at 0).
struct Quintic {
  Eigen::Vector3d p0, v0, b3, b4, b5;
  double duration;

  Quintic(const Eigen::Vector3d& from, const Eigen::Vector3d& velocity, const Eigen::Vector3d& goal, double T)
      : p0(from), v0(velocity), duration(T) {
    const Eigen::Vector3d h = goal - p0 - v0 * T, r = -v0 * T;
    b3 = 10 * h - 4 * r, b4 = 7 * r - 15 * h, b5 = 6 * h - 3 * r;
  }
  Eigen::Vector3d At(double t) const {
    t = std::min(t, duration);
    const double u = t / duration;
    return p0 + v0 * t + b3 * std::pow(u, 3) + b4 * std::pow(u, 4) + b5 * std::pow(u, 5);
  }
};

// A reach from rest fitted to the palm's distance to its goal: it starts at `start` (s, the first frame at
// 0), lasts `duration` and starts `distance` away. `cost`: the squared residuals in units of the tracking
// noise plus the prior's penalty on the duration.
struct FittedReach {
  double start = 0, duration = 1, distance = 0, cost = INFINITY;
};

constexpr double kTrackingNoise = 0.003;  // m per frame, the residuals' scale
constexpr double kPriorSpread = 0.35;     // the prior duration's standard deviation, in log units

struct Candidate {
  double start, duration;  // s
};

// The distances at the reaches' starts that fit `distances` best for each (start, duration) of
// `candidates`, and their costs. The prior: a reach of that distance at `peak_speed`. A pass over the frames
// fits kLanes candidates side by side in vector registers; each lane takes the steps of one candidate fitted
// alone, in the same order, so a fit does not depend on its neighbours (nor, compiled without FMA contraction
// as CMake compiles this file, on the CPU).
void FitDistances(const std::vector<double>& distances, double frame_rate, double peak_speed,
                  const std::vector<Candidate>& candidates, std::vector<FittedReach>* fits) {
  using Pair = double __attribute__((vector_size(2 * sizeof(double))));  // one SSE2 register
  constexpr size_t kPairs = 4, kLanes = 2 * kPairs;
  const Pair zero = {}, one = zero + 1;
  double rr = 0;  // least squares of distance ≈ start distance · share of it left
  for (double d : distances) rr += d * d;
  fits->resize(candidates.size());
  for (size_t first = 0; first < candidates.size(); first += kLanes) {
    const size_t lanes = std::min(kLanes, candidates.size() - first);
    Pair start[kPairs], duration[kPairs], rg[kPairs] = {}, gg[kPairs] = {};
    for (size_t l = 0; l < kLanes; ++l) {  // unused lanes repeat the last candidate
      const Candidate& c = candidates[first + std::min(l, lanes - 1)];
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
    for (size_t l = 0; l < lanes; ++l) {
      const double lane_rg = rg[l / 2][l % 2], lane_gg = gg[l / 2][l % 2];
      FittedReach& fit = (*fits)[first + l];
      fit = {start[l / 2][l % 2], duration[l / 2][l % 2], lane_gg > 0 ? lane_rg / lane_gg : 0, 0};
      fit.cost = std::max(0.0, rr - fit.distance * lane_rg) / (kTrackingNoise * kTrackingNoise);
      if (peak_speed > 0 && fit.distance > 0)
        fit.cost += std::pow(std::log(fit.duration * peak_speed / (1.875 * fit.distance)) / kPriorSpread, 2);
    }
  }
}

constexpr int kFitFrames = 4;            // fewer observed frames say nothing of the profile
constexpr double kShortestReach = 0.25;  // s
constexpr double kLongestReach = 3.0;    // s
constexpr double kEarliestStart = -0.6;  // s before the first frame: the onset's detection lags the motion
constexpr double kApproach = 0.005;      // m the palm must have closed on the goal

}  // namespace

std::optional<double> ObservedTimeLeft(const std::vector<Frame>& held, double frame_rate, Side hand,
                                       const Eigen::Vector3d& goal, double peak_speed) {
  const int n = static_cast<int>(held.size());
  if (n < kFitFrames) return std::nullopt;
  std::vector<double> distances;
  for (const Frame& f : held) distances.push_back((goal - PalmPosition(f.joints, hand)).norm());
  if (distances.front() - distances.back() < kApproach) return std::nullopt;
  const double last = (n - 1) / frame_rate;
  // A coarse grid of starts and (logarithmically spaced) durations, then finer grids around the best.
  constexpr int kStarts = 12, kDurations = 18, kLevels = 6, kReach = 3;
  std::vector<Candidate> candidates;
  candidates.reserve((kStarts + 1) * (kDurations + 1));
  std::vector<FittedReach> fits;
  FittedReach best;
  const auto keep_best = [&] {
    FitDistances(distances, frame_rate, peak_speed, candidates, &fits);
    for (const FittedReach& f : fits)
      if (f.cost < best.cost) best = f;
    candidates.clear();
  };
  double start_step = (last - kEarliestStart) / kStarts,
         log_step = std::log(kLongestReach / kShortestReach) / kDurations;
  for (int a = 0; a <= kStarts; ++a)
    for (int b = 0; b <= kDurations; ++b)
      candidates.push_back({kEarliestStart + a * start_step, kShortestReach * std::exp(b * log_step)});
  keep_best();
  for (int level = 0; level < kLevels; ++level) {
    start_step /= 2, log_step /= 2;
    const FittedReach centre = best;
    for (int a = -kReach; a <= kReach; ++a)
      for (int b = -kReach; b <= kReach; ++b)
        candidates.push_back(
            {std::clamp(centre.start + a * start_step, kEarliestStart, last),
             std::clamp(centre.duration * std::exp(b * log_step), kShortestReach, kLongestReach)});
    keep_best();
  }
  if (best.distance <= 0) return std::nullopt;
  return std::max(0.0, best.start + best.duration - last);
}

std::vector<Pose> MinJerkReaches(const std::vector<Frame>& held, double frame_rate,
                                 const std::vector<ReachGoal>& goals, int horizon) {
  const int n = static_cast<int>(held.size());
  const Pose& now = held.back().joints;
  const int back = std::min(kVelocityFrames, n - 1);
  std::vector<Quintic> paths;
  long longest = 1;
  for (const ReachGoal& g : goals) {
    const Eigen::Vector3d p0 = PalmPosition(now, g.hand);
    const Eigen::Vector3d v0 =
        back > 0 ? Eigen::Vector3d((p0 - PalmPosition(held[n - 1 - back].joints, g.hand)) * frame_rate / back)
                 : Eigen::Vector3d::Zero();
    paths.emplace_back(p0, v0, g.palm_goal, g.duration);
    longest = std::max(longest, std::lround(g.duration * frame_rate));
  }
  const int frames = static_cast<int>(std::min<long>(longest, horizon));
  std::vector<Pose> out;
  for (int k = 1; k <= frames; ++k) {
    // The longest reach's last frame is its end (at rest on the goal) unless the horizon cuts it short.
    const double t = k == longest ? INFINITY : k / frame_rate;
    Pose pose = now;
    for (size_t i = 0; i < goals.size(); ++i) {
      const int offset = static_cast<int>(goals[i].hand) * kHandDims;
      const Eigen::Vector3d shift = paths[i].At(t) - paths[i].p0;
      for (int j = 0; j < kJointsPerHand; ++j) pose.segment<3>(offset + 3 * j) += shift;
    }
    out.push_back(pose);
  }
  return out;
}

Forecast MinJerkReachPredictor::Predict(const PredictorInput& input) const {
  const int n = static_cast<int>(input.frames.size());
  if (n < MinInputFrames())
    throw std::invalid_argument("the minimum-jerk reach needs at least 2 input frames");
  const std::vector<Frame> held = HeldLastTracked(input.frames);
  const Pose& now = held.back().joints;
  Forecast forecast;
  forecast.moving_hand = MovingHand(input.frames);
  const SceneObject* target = GazedObject(input.frames, input.objects);
  if (!target) {
    forecast.frames.push_back(now);
    forecast.end_pose = now;
    forecast.time_to_contact = 1.0 / input.frame_rate;
    ChooseTarget(input.objects, &forecast);
    return forecast;
  }
  const Side hand = ReachingHand(held, target->Centre());
  forecast.moving_hand = hand;
  const Eigen::Vector3d goal = grasp_.GraspPoint(*target, PalmPosition(now, hand), hand);
  const double distance = (goal - PalmPosition(now, hand)).norm();
  double duration = std::max(min_duration_, 1.875 * distance / peak_speed_);
  if (observed_timing_)
    if (const auto left = ObservedTimeLeft(held, input.frame_rate, hand, goal, peak_speed_))
      duration = std::max(1.0 / input.frame_rate, *left);
  forecast.frames = MinJerkReaches(held, input.frame_rate, {{hand, goal, duration}}, horizon_);
  forecast.end_pose = forecast.frames.back();
  forecast.time_to_contact = forecast.frames.size() / input.frame_rate;
  ChooseTarget(input.objects, &forecast);
  return forecast;
}

}  // namespace gazecast
