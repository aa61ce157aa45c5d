// Training-time augmentation: each transform does what it says and nothing else, deterministically.
#include <gtest/gtest.h>

#include <cmath>

#include "gazecast/core/trial_io.hpp"
#include "gazecast/data/synth/generator.hpp"
#include "gazecast/train/augment.hpp"

namespace gazecast::train {
namespace {

Trial Sample() {
  return synth::GenerateSubject(0, synth::SynthOptions{})[2];
}

double BoneLength(const Frame& f, Side side, int a, int b) {
  return (f.Joint(side, a) - f.Joint(side, b)).norm();
}

TEST(Augment, HandSizeScalesTheHandAboutItsWrist) {
  const Trial t = Sample();
  Trial scaled = t;
  ScaleHands(&scaled, 0.85, 1.15);
  for (size_t i = 0; i < t.frames.size(); ++i) {
    const Frame &a = t.frames[i], &b = scaled.frames[i];
    for (Side side : {Side::kLeft, Side::kRight}) {
      if (!a.Tracked(side)) continue;
      const double k = side == Side::kLeft ? 0.85 : 1.15;
      EXPECT_EQ(a.Joint(side, joint::kWrist), b.Joint(side, joint::kWrist));
      EXPECT_NEAR(BoneLength(b, side, joint::kWrist, joint::kMiddleMcp),
                  k * BoneLength(a, side, joint::kWrist, joint::kMiddleMcp), 1e-12);
    }
  }
}

TEST(Augment, TimeWarpReplaysTheTrialFasterOrSlower) {
  const Trial t = Sample();
  const Trial fast = TimeWarp(t, 1.25), slow = TimeWarp(t, 0.8);
  EXPECT_NEAR(fast.frames.size(), (t.frames.size() - 1) / 1.25 + 1, 1.0);
  EXPECT_NEAR(slow.frames.size(), (t.frames.size() - 1) / 0.8 + 1, 1.0);
  EXPECT_EQ(fast.contact_frame, static_cast<int>(std::lround(t.contact_frame / 1.25)));
  EXPECT_NO_THROW(ValidateTrial(fast, "fast"));
  EXPECT_NO_THROW(ValidateTrial(slow, "slow"));
  // Frame k of the fast trial is the original at time 1.25 k: frame 4 is frame 5.
  const Side side = Side::kRight;
  if (t.frames[5].Tracked(side) && fast.frames[4].Tracked(side)) {
    EXPECT_LT((fast.frames[4].Joint(side, 0) - t.frames[5].Joint(side, 0)).norm(), 1e-12);
  }
  const Trial same = TimeWarp(t, 1.0);
  EXPECT_EQ(TrialToJsonText(same), TrialToJsonText(t));
}

TEST(Augment, MirroringSwapsTheHandsAndTwiceIsTheIdentity) {
  const Trial t = Sample();
  Trial m = t;
  Mirror(&m);
  EXPECT_EQ(m.hands, t.hands == HandsUsed::kRight ? HandsUsed::kLeft : HandsUsed::kRight);
  EXPECT_EQ(m.frames[3].tracked[0], t.frames[3].tracked[1]);
  EXPECT_DOUBLE_EQ(m.frames[3].Joint(Side::kLeft, 4).x(), -t.frames[3].Joint(Side::kRight, 4).x());
  EXPECT_DOUBLE_EQ(m.objects[0].keypoints[0].x(), -t.objects[0].keypoints[0].x());
  Mirror(&m);
  EXPECT_EQ(TrialToJsonText(m), TrialToJsonText(t));
}

TEST(Augment, TheWholeSetIsDeterministicKeepsTheFormatAndEachFlagTurnsItsPartOff) {
  const Trial t = Sample();
  AugmentOptions all;
  Rng a(9), b(9);
  const Trial x = Augment(t, all, a), y = Augment(t, all, b);
  EXPECT_EQ(TrialToJsonText(x), TrialToJsonText(y));
  EXPECT_NE(TrialToJsonText(x), TrialToJsonText(t));
  EXPECT_NO_THROW(ValidateTrial(x, "augmented"));
  AugmentOptions none;
  none.SetAll(false);
  EXPECT_FALSE(none.Any());
  Rng c(9);
  EXPECT_EQ(TrialToJsonText(Augment(t, none, c)), TrialToJsonText(t));
  // Dropouts only ever remove observations.
  AugmentOptions drops;
  drops.SetAll(false);
  drops.gaze_dropout = drops.tracking_dropout = true;
  int lost = 0;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    Rng r(seed);
    const Trial d = Augment(t, drops, r);
    ASSERT_EQ(d.frames.size(), t.frames.size());
    for (size_t i = 0; i < t.frames.size(); ++i) {
      EXPECT_LE(d.frames[i].gaze_valid, t.frames[i].gaze_valid);
      for (int s = 0; s < 2; ++s) EXPECT_LE(d.frames[i].tracked[s], t.frames[i].tracked[s]);
      lost += d.frames[i].gaze_valid != t.frames[i].gaze_valid;
    }
  }
  EXPECT_GT(lost, 0);
}

}  // namespace
}  // namespace gazecast::train
