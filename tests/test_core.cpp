// The core layer's shared rules: what the sensors missed, the position error, progress lines.
#include <gtest/gtest.h>

#include <cstdio>

#include "gazecast/core/held_frames.hpp"
#include "gazecast/core/progress.hpp"

namespace gazecast {
namespace {

Frame Seen(double left_x, double gaze_x) {
  Frame f;
  f.tracked[0] = true;
  f.joints.head<kHandDims>().setConstant(left_x);
  f.gaze_valid = true;
  f.gaze = {gaze_x, 0, 0};
  return f;
}

TEST(HeldFrames, UntrackedHandsAndInvalidGazeHoldTheLastObservedValues) {
  std::vector<Frame> frames(5);
  frames[1] = Seen(1.0, 10.0);
  frames[3] = Seen(3.0, 30.0);
  frames[0].joints.setConstant(-7);  // numbers of an untracked hand carry nothing
  frames[2].joints.setConstant(-7);
  HoldLastTracked(&frames);
  const double left[] = {1, 1, 1, 3, 3}, gaze[] = {10, 10, 10, 30, 30};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(frames[i].joints(0), left[i]) << i;
    EXPECT_EQ(frames[i].gaze.x(), gaze[i]) << i;
    EXPECT_TRUE(frames[i].joints.tail<kHandDims>().isZero()) << "the right hand was never seen: zero";
  }
  EXPECT_FALSE(frames[0].tracked[0]);  // flags still say what was observed
  EXPECT_FALSE(frames[4].gaze_valid);
  EXPECT_TRUE(frames[3].tracked[0]);
}

TEST(PalmError, IsThePalmDistanceAveragedOverBothHands) {
  Pose a = Pose::Zero(), b = Pose::Zero();
  for (int j = 0; j < kJointsPerHand; ++j) b(kHandDims + 3 * j) = 0.2;  // the right hand 0.2 m along x
  EXPECT_DOUBLE_EQ(PalmError(a, b), 0.1);
  EXPECT_DOUBLE_EQ(PalmError(b, b), 0.0);
}

TEST(Progress, EtaComesFromEachKindsMeasuredRate) {
  Progress p(nullptr, "test", {{"fast", 100}, {"slow", 10}});
  EXPECT_LT(p.Eta(), 0);    // nothing measured yet
  p.Done("fast", 50, 5.0);  // 0.1 s a unit; "slow" not measured: costs the same
  EXPECT_NEAR(p.Eta(), 50 * 0.1 + 10 * 0.1, 1e-9);
  p.Done("slow", 5, 10.0);  // 2 s a unit
  EXPECT_NEAR(p.Eta(), 50 * 0.1 + 5 * 2.0, 1e-9);
  EXPECT_EQ(Progress::Duration(3725), "1h02m");
  EXPECT_EQ(Progress::Duration(187), "3m07s");
  EXPECT_EQ(Progress::Duration(12), "12s");
}

}  // namespace
}  // namespace gazecast
