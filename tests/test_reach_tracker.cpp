// The one causal onset detector: one reach per trial through the generator's tracker noise and dropouts, and
// thresholds that follow a noisier tracker, so that its jitter at rest neither starts a reach nor keeps one
// going.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "gazecast/core/kinematics.hpp"
#include "gazecast/core/reach_tracker.hpp"
#include "gazecast/core/rng.hpp"
#include "gazecast/data/synth/generator.hpp"
#include "gazecast/eval/onset_agreement.hpp"

namespace gazecast {
namespace {

std::vector<Trial> Subject(int index) {
  return synth::GenerateSubject(index, synth::SynthOptions{});
}

// Every coordinate of every tracked joint moved by Gaussian noise of `sd` metres, anew in every frame.
Trial Jittered(Trial t, double sd, Rng& rng) {
  for (Frame& f : t.frames)
    for (int j = 0; j < 2 * kJointsPerHand; ++j)
      if (f.tracked[j / kJointsPerHand])
        for (int a = 0; a < 3; ++a) f.joints[3 * j + a] += rng.Normal(0, sd);
  return t;
}

// A right hand alone at 30 Hz fed to a tracker: every joint at `palm` plus Gaussian noise of `sd` metres, or
// the hand out of view.
class RightHandStream {
 public:
  explicit RightHandStream(uint64_t seed) : rng_(seed) {}
  ReachTracker::Change Add(double sd, const Eigen::Vector3d& palm, bool seen = true) {
    Frame f;
    f.t = t_;
    t_ += 1.0 / 30;
    f.tracked[1] = seen;
    if (seen)
      for (int j = 0; j < kJointsPerHand; ++j)
        for (int a = 0; a < 3; ++a) f.joints[kHandDims + 3 * j + a] = palm[a] + rng_.Normal(0, sd);
    return tracker.Add(f);
  }
  ReachTracker tracker;

 private:
  Rng rng_;
  double t_ = 0;
};

TEST(ReachTracker, FindsOneReachPerTrialThroughTrackerNoiseAndDropouts) {
  int trials = 0, within = 0;
  for (const Trial& t : Subject(1)) {
    const auto spans = FindReaches(t.frames, OnsetConfig{});
    ASSERT_FALSE(spans.empty()) << t.motion;
    const int onset = DetectedOnset(t, OnsetConfig{});
    ASSERT_GE(onset, 0);
    const int offline = OfflineOnset(t);
    ++trials;
    within += std::abs(onset - offline) <= 4;  // causal, so a few frames after the centred estimate
    EXPECT_GE(onset, offline - 12) << t.motion << ": a false start long before the reach";
  }
  EXPECT_GE(within, trials * 9 / 10);

  Trial lossy = Subject(1).front();  // the moving hand lost for 3 frames mid-reach: still one reach
  const int onset = DetectedOnset(lossy, OnsetConfig{});
  const int mid = (onset + lossy.contact_frame) / 2;
  for (int i = mid; i < mid + 3; ++i) lossy.frames[i].tracked[1] = lossy.frames[i].tracked[0] = false;
  const auto spans = FindReaches(lossy.frames, OnsetConfig{});
  EXPECT_EQ(DetectedOnset(lossy, OnsetConfig{}), onset);
  bool covers_contact = false;
  for (const auto& s : spans) covers_contact |= s.first == onset && s.last >= lossy.contact_frame;
  EXPECT_TRUE(covers_contact);
}

// 10 mm of jitter per joint and axis (the generator's tracker has 1-2 mm and a 1.5-3 mm wobble): at rest the
// palm speed is then mostly above the rest threshold and often above the onset threshold.
TEST(ReachTracker, ThresholdsFollowANoisierTrackerSoThatItsJitterStartsNoReach) {
  OnsetConfig fixed;
  fixed.noise_speed = 0;
  const OnsetConfig following;
  Rng rng(5);
  std::vector<Trial> clean, noisy;
  for (int subject : {1, 2})
    for (const Trial& t : Subject(subject)) {
      clean.push_back(t);
      noisy.push_back(Jittered(t, 0.010, rng));
    }
  const auto with_fixed = eval::MeasureOnsets(noisy, clean, fixed),
             with_following = eval::MeasureOnsets(noisy, clean, following);
  const int trials = with_fixed.trials;
  std::cout << trials << " trials with 10 mm jitter, onsets more than 4 frames before the clean one: fixed "
            << with_fixed.early << ", following the noise " << with_following.early
            << "; following and on time " << with_following.on_time << "\n";
  EXPECT_GT(with_fixed.early, trials / 2) << "the fixed thresholds should start most reaches on the jitter";
  EXPECT_LT(with_following.early, trials / 4);
  EXPECT_GT(with_following.on_time, trials * 3 / 4);
  const auto as_generated = eval::MeasureOnsets(clean, clean, following);
  EXPECT_LT(as_generated.early + as_generated.late + as_generated.not_found, trials / 10);
}

TEST(ReachTracker, OnTheGeneratorsTrackerTheThresholdsFollowingItsNoiseStartNoReachLater) {
  OnsetConfig fixed;
  fixed.noise_speed = 0;
  int later = 0, trials = 0;
  for (const Trial& t : Subject(3)) {
    const int with_fixed = DetectedOnset(t, fixed), with_following = DetectedOnset(t, OnsetConfig{});
    ASSERT_GE(with_following, 0) << t.motion;
    ++trials;
    later += with_following > std::max(with_fixed, OfflineOnset(t) + 6);
  }
  EXPECT_LE(later, trials / 30);
}

TEST(ReachTracker, ARestLongerThanTheNoiseWindowAtAQuieterLevelBringsTheThresholdsBack) {
  // A hand jittering 14 mm at rest (palm speeds near 0.08 m/s), then still (1 mm): once the quiet frames
  // fill the noise window, a slow reach at 0.18 m/s, under the raised onset threshold but over the fixed
  // one, starts a reach again.
  RightHandStream hand(9);
  const ReachTracker& tracker = hand.tracker;
  double raised = 0;
  for (int i = 0; i < 60; ++i) {
    EXPECT_NE(hand.Add(0.014, Eigen::Vector3d::Zero()), ReachTracker::Change::kStarted) << "frame " << i;
    raised = std::max(raised, tracker.OnsetThreshold());
  }
  EXPECT_GT(raised, 0.18);
  for (int i = 0; i < 30; ++i) hand.Add(0.001, Eigen::Vector3d::Zero());
  EXPECT_EQ(tracker.OnsetThreshold(), OnsetConfig{}.onset_speed);
  EXPECT_EQ(tracker.RestThreshold(), OnsetConfig{}.rest_speed);
  bool started = false;
  for (int i = 0; i < 20 && !started; ++i)
    started = hand.Add(0.001, Eigen::Vector3d(0.18 * i / 30, 0, 0)) == ReachTracker::Change::kStarted;
  EXPECT_TRUE(started);
}

TEST(ReachTracker, FramesWithoutAHandAreNoQuietToMeasure) {
  // A hand jittering 14 mm, then out of view for a second, then back as jittery: the frames without it
  // must not pull the noise down, or the jitter would start a reach as soon as it is back.
  RightHandStream hand(4);
  const ReachTracker& tracker = hand.tracker;
  auto add = [&](bool seen) { return hand.Add(0.014, Eigen::Vector3d::Zero(), seen); };
  for (int i = 0; i < 45; ++i) add(true);
  const double raised = tracker.OnsetThreshold();
  EXPECT_GT(raised, OnsetConfig{}.onset_speed);
  for (int i = 0; i < 30; ++i) add(false);
  EXPECT_EQ(tracker.OnsetThreshold(), raised);
  for (int i = 0; i < 60; ++i) EXPECT_NE(add(true), ReachTracker::Change::kStarted) << "frame " << i;
}

// A yaw and a shift of the world change every palm speed in its last bits; no threshold may then flip.
TEST(ReachTracker, ARigidMotionOfTheWorldMovesNoOnset) {
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.52, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d shift(0.15, -0.10, 0.75);
  int trials = 0;
  for (int subject : {1, 2, 3, 4}) {
    for (const Trial& t : Subject(subject)) {
      Trial moved = t;
      for (Frame& f : moved.frames)
        for (int j = 0; j < 2 * kJointsPerHand; ++j)
          f.joints.segment<3>(3 * j) = turn * f.joints.segment<3>(3 * j) + shift;
      ASSERT_EQ(DetectedOnset(moved, OnsetConfig{}), DetectedOnset(t, OnsetConfig{}))
          << t.subject << " " << t.motion;
      ++trials;
    }
  }
  EXPECT_GT(trials, 100);
}

// The same trial with its motion `frames` frames later (earlier when negative), the time stamps and the
// contact frame kept (as a reference must have them).
Trial Delayed(const Trial& t, int frames) {
  Trial d = t;
  const int n = static_cast<int>(t.frames.size());
  for (int i = 0; i < n; ++i) {
    d.frames[i] = t.frames[std::clamp(i - frames, 0, n - 1)];
    d.frames[i].t = t.frames[i].t;
  }
  return d;
}

// Each reference is its trial moved so that the detected onset is 4 or 5 frames at 30 Hz before the
// reference's offline one, or 6 or 7 after it: the edges of on time, at 30 Hz and at 60 Hz.
TEST(ReachTracker, OnsetsAtTheEdgesOfOnTimeAreCountedOnTheRightSide) {
  for (const double rate : {30.0, 60.0}) {
    synth::SynthOptions options;
    options.frame_rate = rate;
    std::vector<Trial> trials = synth::GenerateSubject(2, options);
    trials.resize(8);
    const OnsetConfig config;
    const int per_30_hz_frame = static_cast<int>(rate / 30);
    const int offsets[] = {-4, -5, 6, 7};  // detected − reference, frames at 30 Hz
    std::vector<Trial> references;
    double offset_sum = 0;
    for (size_t i = 0; i < trials.size(); ++i) {
      const int own = DetectedOnset(trials[i], config) - OfflineOnset(trials[i]);
      const int wanted = offsets[i % 4] * per_30_hz_frame;
      references.push_back(Delayed(trials[i], own - wanted));
      ASSERT_EQ(DetectedOnset(trials[i], config) - OfflineOnset(references.back()), wanted)
          << rate << " " << i;
      offset_sum += offsets[i % 4];
    }
    const auto a = eval::MeasureOnsets(trials, references, config);
    EXPECT_EQ(a.trials, 8) << rate;
    EXPECT_EQ(a.early, 2) << rate;
    EXPECT_EQ(a.on_time, 4) << rate;
    EXPECT_EQ(a.late, 2) << rate;
    EXPECT_EQ(a.not_found, 0) << rate;
    EXPECT_DOUBLE_EQ(a.mean_offset_frames, offset_sum / 8) << rate;

    std::vector<Trial> shorter = references;
    shorter[3].frames.pop_back();
    EXPECT_THROW(eval::MeasureOnsets(trials, shorter, config), std::invalid_argument);
    shorter.pop_back();
    EXPECT_THROW(eval::MeasureOnsets(trials, shorter, config), std::invalid_argument);
  }
}

TEST(ReachTracker, TheNoiseSettingsTravelWithTheOthersAndAnOlderFileKeepsFixedThresholds) {
  OnsetConfig c;
  c.noise_speed = 0.07;
  c.noise_frames = 21;
  EXPECT_EQ(OnsetConfigFromJson(ToJson(c)), c);
  nlohmann::json older = ToJson(OnsetConfig{});
  older.erase("noise_speed");
  older.erase("noise_frames");
  OnsetConfig fixed;
  fixed.noise_speed = 0;
  EXPECT_EQ(OnsetConfigFromJson(older), fixed);
}

}  // namespace
}  // namespace gazecast
