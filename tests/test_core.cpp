// The core layer's shared rules: what the sensors missed, the position error, progress lines, where a palm
// rests on an object.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "gazecast/core/grasp_offsets.hpp"
#include "gazecast/core/held_frames.hpp"
#include "gazecast/core/progress.hpp"
#include "gazecast/core/rng.hpp"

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

// The grasp point turns with the reach and mirrors with the hand: an offset along the palm's way to the
// object, across it to the hand's side and up lands at the same place relative to palm and object under any
// yaw and shift of the world frame. A label
// not kept falls back to the object's shape, then to every object; the JSON form reads back the same.
TEST(GraspOffsets, FollowTheReachAndFallBackFromLabelToShapeToAll) {
  GraspOffsets g;
  g.by_label["book"] = {-0.1, 0.02, 0.06};
  g.by_shape[2] = {0.01, 0, 0.08};
  g.overall = GraspOffset(0, 0, 0.05);
  SceneObject book{1, "book", {{0.5, 0.1, 0.8}, {0.7, 0.1, 0.8}, {0.7, 0.3, 0.8}, {0.5, 0.3, 0.8}}};
  const Eigen::Vector3d palm(0.6, -0.3, 0.9);  // the book's centre is 0.5 m ahead in +y
  const Eigen::Vector3d point = g.GraspPoint(book, palm, Side::kRight);  // across: +x, the right hand's side
  EXPECT_NEAR((point - Eigen::Vector3d(0.6 + 0.02, 0.2 - 0.1, 0.86)).norm(), 0, 1e-12);
  EXPECT_NEAR((g.GraspPoint(book, palm, Side::kLeft) - Eigen::Vector3d(0.6 - 0.02, 0.2 - 0.1, 0.86)).norm(),
              0, 1e-12);

  Rng rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const double yaw = rng.Uniform(-M_PI, M_PI);
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d shift(rng.Uniform(-1, 1), rng.Uniform(-1, 1), 0);
    SceneObject moved = book;
    for (auto& k : moved.keypoints) k = turn * k + shift;
    EXPECT_NEAR((g.GraspPoint(moved, turn * palm + shift, Side::kRight) - (turn * point + shift)).norm(), 0,
                1e-12)
        << yaw;
  }

  const SceneObject pen{2, "pen", {{0, 0, 0}, {0.1, 0, 0}}}, cup{3, "cup", {{0, 0, 0}}};
  EXPECT_EQ(g.For(pen), GraspOffset(0.01, 0, 0.08));  // no "pen": the two-point shape's
  EXPECT_EQ(g.For(cup), GraspOffset(0, 0, 0.05));     // no label, no shape: every object's
  EXPECT_EQ(GraspOffsets{}.GraspPoint(cup, palm, Side::kLeft), cup.Centre());
  // A palm right above the centre has no way along: only the up offset applies.
  EXPECT_NEAR((g.GraspPoint(book, book.Centre() + Eigen::Vector3d(0, 0, 0.2), Side::kRight) -
               (book.Centre() + Eigen::Vector3d(0, 0, 0.06)))
                  .norm(),
              0, 1e-12);

  const GraspOffsets back = GraspOffsetsFromJson(ToJson(g));
  EXPECT_EQ(back.by_label, g.by_label);
  EXPECT_EQ(back.by_shape, g.by_shape);
  EXPECT_EQ(back.overall, g.overall);
  EXPECT_TRUE(GraspOffsetsFromJson(nlohmann::json::object()).Empty());
  EXPECT_THROW(GraspOffsetsFromJson({{"overall", {0.1, 0.2}}}), std::invalid_argument);
  EXPECT_THROW(GraspOffsetsFromJson({{"by_label", {{"book", {0.1, NAN, 0}}}}}), std::exception);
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
