// The reaches' goals, and the timed reach's fit: it reads a reach's timing back from the frames observed,
// and its candidates fitted side by side in vector lanes come out as the scalar fit gives them, to the bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "gazecast/core/rng.hpp"
#include "gazecast/model/kernels.hpp"
#include "gazecast/predict/min_jerk_reach.hpp"
#include "gazecast/predict/reach_fit.hpp"
#include "gazecast/predict/reach_timing.hpp"

namespace {

using namespace gazecast;

// `frames` frames at `rate` in which the left hand is tracked and every joint at palm_at(time).
template <class PalmAt>
std::vector<Frame> TrackedPalmPath(int frames, double rate, const PalmAt& palm_at) {
  std::vector<Frame> held(frames);
  for (int i = 0; i < frames; ++i) {
    for (int j = 0; j < kJointsPerHand; ++j) held[i].SetJoint(Side::kLeft, j, palm_at(i / rate));
    held[i].tracked[static_cast<int>(Side::kLeft)] = true;
  }
  return held;
}

// A reach's goals are one per hand: a second goal for either hand is refused.
TEST(ReachTiming, AReachHasOneGoalPerHand) {
  ReachGoals goals({Side::kLeft, Eigen::Vector3d(0.3, 0.1, 0.8), 0.6});
  EXPECT_THROW(goals.Add({Side::kLeft, Eigen::Vector3d(0.4, 0.1, 0.8), 0.7}), std::invalid_argument);
  goals.Add({Side::kRight, Eigen::Vector3d(0.5, -0.1, 0.8), 0.9});
  EXPECT_EQ(goals.size(), 2u);
  EXPECT_THROW(goals.Add({Side::kRight, Eigen::Vector3d(0.5, -0.1, 0.8), 0.9}), std::invalid_argument);
  EXPECT_EQ(goals[1].hand, Side::kRight);
}

// A palm that accelerates uniformly: the fitted start velocity is its velocity at the newest frame, the mean
// over the last 4 frames its velocity 2 frames before; with 3 frames the fit falls back to the mean.
TEST(ReachTiming, TheFittedStartVelocityIsTheNewestFramesVelocity) {
  const double rate = 30;
  const Eigen::Vector3d from(0.1, -0.3, 0.9), velocity(0.4, 0.2, -0.1), acceleration(2.0, -1.0, 0.5);
  const auto palm_at = [&](double t) {
    return Eigen::Vector3d(from + velocity * t + 0.5 * acceleration * t * t);
  };
  for (int frames : {3, 4, 6, 10}) {
    const std::vector<Frame> held = TrackedPalmPath(frames, rate, palm_at);
    const double newest = (frames - 1) / rate, lag = std::min(4, frames - 1) / 2.0 / rate;
    const Eigen::Vector3d fitted = StartPalmVelocity(held, rate, Side::kLeft, StartVelocity::kFittedAtNewest);
    const Eigen::Vector3d mean = StartPalmVelocity(held, rate, Side::kLeft, StartVelocity::kMeanOfLastFrames);
    EXPECT_LT((mean - (velocity + acceleration * (newest - lag))).norm(), 1e-9) << frames << " frames";
    const Eigen::Vector3d want = frames >= 4 ? velocity + acceleration * newest : mean;
    EXPECT_LT((fitted - want).norm(), 1e-9) << frames << " frames";
  }
  EXPECT_EQ(StartPalmVelocity(std::vector<Frame>(1), rate, Side::kRight, StartVelocity::kFittedAtNewest),
            Eigen::Vector3d::Zero());
}

// The fit reads the last 6 frames and no others, and only frames in which the hand was tracked: with the hand
// lost in any of them (its pose held), the start velocity is the mean over the last 4.
TEST(ReachTiming, TheFittedStartVelocityReadsTheLastSixTrackedFrames) {
  const double rate = 30;
  const auto palm_at = [](double t) { return Eigen::Vector3d(0.2 + 0.5 * t + 1.5 * t * t, 0.1, 0.9); };
  const std::vector<Frame> held = TrackedPalmPath(10, rate, palm_at);
  const auto fitted = [&](const std::vector<Frame>& frames) {
    return StartPalmVelocity(frames, rate, Side::kLeft, StartVelocity::kFittedAtNewest);
  };
  const auto moved = [&](size_t frame) {
    std::vector<Frame> frames = held;
    for (int j = 0; j < kJointsPerHand; ++j)
      frames[frame].SetJoint(Side::kLeft, j,
                             frames[frame].Joint(Side::kLeft, j) + Eigen::Vector3d(0.01, 0, 0));
    return frames;
  };
  EXPECT_EQ(fitted(moved(3)), fitted(held)) << "the 7th newest frame is not read";
  EXPECT_GT((fitted(moved(4)) - fitted(held)).norm(), 0.01) << "the 6th newest frame is read";
  std::vector<Frame> lost = held;
  for (size_t i : {8, 9}) {
    for (int j = 0; j < kJointsPerHand; ++j) lost[i].SetJoint(Side::kLeft, j, lost[7].Joint(Side::kLeft, j));
    lost[i].tracked[static_cast<int>(Side::kLeft)] = false;
  }
  EXPECT_EQ(fitted(lost), StartPalmVelocity(lost, rate, Side::kLeft, StartVelocity::kMeanOfLastFrames));
}

// A palm that reaches from rest along a minimum-jerk profile: the time left is read back from the frames
// observed, whatever the reach's speed (the prior's 0.85 m/s gives 1.1 s here): to within a frame from 12
// noise-free frames, and to a tenth of the reach from 8 (where the prior weighs more) or with 2 mm of noise.
TEST(ReachTiming, ObservedTimeLeftRecoversTheReachTiming) {
  const double rate = 30, start = -0.1;  // the reach began 3 frames before the first observed one
  const Eigen::Vector3d from(0.1, -0.3, 0.9), goal(0.45, 0.05, 0.95);
  Rng rng(3);
  for (double duration : {0.6, 0.9, 1.4})
    for (int frames : {8, 12, 16, 24})
      for (double noise : {0.0, 0.002}) {
        if ((frames - 1) / rate > start + 0.8 * duration) continue;  // the reach is nearly over
        std::vector<Frame> held(frames);
        for (int i = 0; i < frames; ++i) {
          const double u = std::clamp((i / rate - start) / duration, 0.0, 1.0);
          const double share = u * u * u * (10 - 15 * u + 6 * u * u);
          const Eigen::Vector3d palm = from + share * (goal - from) +
                                       noise * Eigen::Vector3d(rng.Normal(), rng.Normal(), rng.Normal());
          for (int j = 0; j < kJointsPerHand; ++j) held[i].SetJoint(Side::kRight, j, palm);
          held[i].tracked[0] = held[i].tracked[1] = true;
        }
        const auto left = ObservedTimeLeft(held, rate, Side::kRight, goal, /*peak_speed=*/0.85);
        ASSERT_TRUE(left.has_value()) << duration << " s, " << frames << " frames";
        const double truth = start + duration - (frames - 1) / rate;
        EXPECT_NEAR(*left, truth, noise > 0 || frames < 12 ? 0.1 * duration : 0.02)
            << duration << " s, " << frames << " frames, noise " << noise;
      }
  std::vector<Frame> still(10);  // a palm that does not approach has no reach to read
  EXPECT_FALSE(ObservedTimeLeft(still, rate, Side::kRight, goal).has_value());
}

// The sums as the fit before its lanes (commit a744836) took them, one candidate in one pass over the frames;
// the fit from the sums is the library's.
FittedReach ScalarFit(const std::vector<double>& distances, double rate, double peak_speed,
                      const ReachCandidate& c) {
  double rr = 0, rg = 0, gg = 0;
  for (size_t i = 0; i < distances.size(); ++i) {
    const double u = std::clamp((i / rate - c.start) / c.duration, 0.0, 1.0);
    const double left = 1 - u * u * u * (10 - 15 * u + 6 * u * u);
    rr += distances[i] * distances[i], rg += distances[i] * left, gg += left * left;
  }
  return FitFromSums(c, rr, rg, gg, peak_speed);
}

bool SameBits(const FittedReach& a, const FittedReach& b) {
  const double x[] = {a.start, a.duration, a.distance, a.cost},
               y[] = {b.start, b.duration, b.distance, b.cost};
  return std::memcmp(x, y, sizeof x) == 0;
}

// Candidate counts that fill no, one and several passes of lanes, phases clamped at either end, palms that
// approach, stand still or recede, with and without the prior: every fit is the scalar one's, bit for bit.
void ExpectTheScalarFits(ReachFit fit, const char* variant) {
  Rng rng(11);
  const double rate = 30;
  for (int frames : {4, 9, 44})
    for (double peak_speed : {0.0, 0.85})
      for (size_t count : {0, 1, 7, 8, 9, 49, 247}) {
        std::vector<double> distances;
        const double slope = rng.Uniform(-0.01, 0.02);
        for (int i = 0; i < frames; ++i)
          distances.push_back(std::max(0.0, 0.4 - slope * i + rng.Normal(0, 0.003)));
        std::vector<ReachCandidate> candidates;
        for (size_t k = 0; k < count; ++k)
          candidates.push_back({rng.Uniform(-1.0, 2.0), rng.Uniform(0.25, 3.0)});
        std::vector<FittedReach> fits(count);
        fit(distances.data(), distances.size(), rate, peak_speed, candidates.data(), count, fits.data());
        for (size_t k = 0; k < count; ++k) {
          const FittedReach scalar = ScalarFit(distances, rate, peak_speed, candidates[k]);
          EXPECT_TRUE(SameBits(fits[k], scalar))
              << variant << ", " << frames << " frames, " << count << " candidates, #" << k << ": distance "
              << fits[k].distance << " against " << scalar.distance << ", cost " << fits[k].cost
              << " against " << scalar.cost;
        }
      }
}

TEST(ReachTiming, BaselineLanesFitAsTheScalarFitDoes) {
  ExpectTheScalarFits(FitReachDistancesBaseline, "baseline");
}

TEST(ReachTiming, Avx2LanesFitAsTheScalarFitDoes) {
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "this CPU has no AVX2";
  ExpectTheScalarFits(FitReachDistancesAvx2, "avx2");
}

TEST(ReachTiming, Avx512LanesFitAsTheScalarFitDoes) {
  if (!__builtin_cpu_supports("avx512f")) GTEST_SKIP() << "this CPU has no AVX-512";
  ExpectTheScalarFits(FitReachDistancesAvx512, "avx512f");
}

// The fit runs the widest variant the networks' kernels run.
TEST(ReachTiming, TheFitFollowsTheKernelsInstructionSet) {
  using model::kernels::VectorIsa;
  const VectorIsa isa = model::kernels::ChosenVectorIsa();
  const ReachFit expected = isa == VectorIsa::kAvx512    ? FitReachDistancesAvx512
                            : isa == VectorIsa::kAvx2Fma ? FitReachDistancesAvx2
                                                         : FitReachDistancesBaseline;
  EXPECT_EQ(ChosenReachFit(), expected) << model::kernels::InstructionSet();
  ExpectTheScalarFits(FitReachDistances, model::kernels::InstructionSet());
}

}  // namespace
