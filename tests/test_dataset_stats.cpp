#include <gtest/gtest.h>

#include "gazecast/core/kinematics.hpp"
#include "gazecast/data/dataset_stats.hpp"

namespace gazecast {
namespace {

// A hand-made trial: the right hand rests, then moves its whole skeleton 0.4 m along +y by a symmetric
// minimum-jerk profile in 0.9 s, while gaze sits on the target from `gaze_on` seconds.
Trial KnownReach(double gaze_on) {
  Trial t;
  t.subject = "K";
  t.motion = "pick_bottle";
  t.hands = HandsUsed::kRight;
  t.frame_rate = 30.0;
  t.source = "test";
  t.objects.push_back({3, "bottle", {{0.0, 0.5, 0.0}, {0.0, 0.5, 0.2}}});
  t.target_ids = {3};
  constexpr double kOnset = 0.5, kDuration = 0.9, kDistance = 0.4;
  const int frames = 60;
  for (int i = 0; i < frames; ++i) {
    Frame f;
    f.t = i / 30.0;
    const double tau = std::clamp((f.t - kOnset) / kDuration, 0.0, 1.0);
    const double s = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
    for (int j = 0; j < kJointsPerHand; ++j) {
      f.SetJoint(Side::kRight, j, Eigen::Vector3d(0.01 * j, 0.1 + kDistance * s, 0.03));
      f.SetJoint(Side::kLeft, j, Eigen::Vector3d(-0.2 - 0.01 * j, 0.1, 0.03));
    }
    f.tracked[0] = f.tracked[1] = true;
    f.gaze_valid = true;
    f.gaze = f.t >= gaze_on ? Eigen::Vector3d(0.02, 0.5, 0.1) : Eigen::Vector3d(0.5, 0.2, 0.0);
    t.frames.push_back(f);
  }
  t.contact_frame = static_cast<int>(std::round((kOnset + kDuration) * 30.0));
  return t;
}

TEST(DatasetStats, MeasuresAKnownReach) {
  const TrialMeasures m = MeasureTrial(KnownReach(0.2));
  ASSERT_EQ(m.reaches.size(), 1u);
  EXPECT_NEAR(m.reaches[0].duration, 0.9, 2.0 / 30.0);
  EXPECT_NEAR(m.reaches[0].peak_wrist_speed, 1.875 * 0.4 / 0.9, 0.03);  // smoothing shaves a little
  EXPECT_NEAR(m.gaze_lead, 1.4 - 0.2, 1.0 / 30.0 + 1e-9);
  EXPECT_NEAR(m.reaches[0].gaze_to_onset, 0.5 - 0.2, 2.0 / 30.0);
  EXPECT_LT(m.bone_length_spread, 1e-12);  // a rigid translation keeps every bone's length
}

TEST(DatasetStats, AReachBeforeAnyLookIsCounted) {
  const DatasetSummary s = SummariseDataset({KnownReach(1.0)});
  EXPECT_EQ(s.reaches_without_gaze, 1u);
  EXPECT_NEAR(s.gaze_lead.median, 0.4, 1.0 / 30.0 + 1e-9);
}

TEST(DatasetStats, GazeOffTheTargetAtContactHasNoLead) {
  Trial t = KnownReach(0.2);
  for (auto& f : t.frames) f.gaze = Eigen::Vector3d(0.5, 0.2, 0.0);
  EXPECT_LT(MeasureTrial(t).gaze_lead, 0.0);
}

TEST(SceneObject, DistanceToPointSegmentAndOutline) {
  const SceneObject point{1, "earphone", {{0, 0, 0}}};
  const SceneObject pen{2, "pen", {{0, 0, 0}, {1, 0, 0}}};
  const SceneObject paper{3, "paper", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}};
  EXPECT_DOUBLE_EQ(point.DistanceTo({3, 4, 0}), 5.0);
  EXPECT_DOUBLE_EQ(pen.DistanceTo({0.5, 2, 0}), 2.0);
  EXPECT_DOUBLE_EQ(pen.DistanceTo({-3, 4, 0}), 5.0);
  EXPECT_DOUBLE_EQ(paper.DistanceTo({0.5, 0.5, 0.25}), 0.25);  // above the sheet
  EXPECT_DOUBLE_EQ(paper.DistanceTo({2, 0.5, 0}), 1.0);        // beside it
}

TEST(Kinematics, UntrackedFramesAreBridgedNotZeroed) {
  Trial t = KnownReach(0.2);
  for (int i = 20; i < 24; ++i) {
    t.frames[i].tracked[1] = false;
    t.frames[i].joints.segment<kHandDims>(kHandDims).setZero();
  }
  const auto track = SmoothedTrack(t, Side::kRight, joint::kWrist, 1);
  for (int i = 20; i < 24; ++i) EXPECT_GT(track[i].y(), 0.09) << i;
}

}  // namespace
}  // namespace gazecast
