#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "gazecast/core/trial_io.hpp"
#include "gazecast/data/dataset_stats.hpp"
#include "gazecast/data/synth/generator.hpp"
#include "gazecast/data/synth/reach.hpp"

namespace gazecast::synth {
namespace {

TEST(Synth, SameSeedSameTrialsOtherSeedOtherTrials) {
  SynthOptions a;
  a.seed = 11;
  SynthOptions b = a;
  b.seed = 12;
  const auto first = GenerateSubject(3, a), again = GenerateSubject(3, a), other = GenerateSubject(3, b);
  ASSERT_EQ(first.size(), again.size());
  for (size_t i = 0; i < first.size(); ++i) EXPECT_EQ(TrialToJsonText(first[i]), TrialToJsonText(again[i]));
  EXPECT_NE(TrialToJsonText(first[0]), TrialToJsonText(other[0]));
}

TEST(Synth, EachSubjectFollowsThePaperProtocol) {
  SynthOptions options;
  int earphone_pairs = 0, earphone_singles = 0;
  std::set<Side> dominant_hands;
  for (int s = 0; s < options.subjects; ++s) {
    const Subject subject = MakeSubject(s, options.seed, StyleOf(s, options));
    EXPECT_EQ(subject.style, s % 2 == 0 ? Style::kReference : Style::kVaried) << "mixed: every other subject";
    dominant_hands.insert(subject.dominant);
    EXPECT_GE(subject.bones.hand_length, 0.17);
    EXPECT_LE(subject.bones.hand_length, 0.20);
    const auto trials = GenerateSubject(s, options);
    ASSERT_EQ(trials.size(), 31u);
    std::map<std::string, int> per_motion;
    for (const Trial& t : trials) {
      ++per_motion[t.motion];
      EXPECT_NO_THROW(ValidateTrial(t, t.subject + " " + t.motion));
      EXPECT_EQ(t.subject, subject.id);
      EXPECT_GE(t.objects.size(), t.target_ids.size() + 2) << "distractors share the table";
      EXPECT_LE(t.objects.size(), static_cast<size_t>(kMaxObjects));
      const HandsUsed preferred = subject.dominant == Side::kLeft ? HandsUsed::kLeft : HandsUsed::kRight;
      if (t.motion == "write_on_paper") {
        EXPECT_EQ(t.hands, HandsUsed::kBoth);
        std::set<std::string> labels;
        for (int id : t.target_ids) labels.insert(t.FindObject(id)->label);
        EXPECT_EQ(labels, (std::set<std::string>{"paper", "pen"}));
      } else if (t.motion == "pick_earphones" && t.hands == HandsUsed::kBoth) {
        ++earphone_pairs;
        EXPECT_EQ(t.target_ids.size(), 2u);
      } else {
        if (t.motion == "pick_earphones") ++earphone_singles;
        EXPECT_EQ(t.hands, preferred) << t.motion;
        EXPECT_EQ(t.target_ids.size(), 1u);
      }
    }
    for (const auto& motion : kMotions)
      EXPECT_EQ(per_motion[motion], motion == "write_on_paper" ? 1 : 5) << motion;
  }
  EXPECT_GT(earphone_pairs, 0);
  EXPECT_GT(earphone_singles, 0);
  EXPECT_EQ(dominant_hands.size(), 2u) << "some subjects are left-handed";
}

TEST(Synth, BoneLengthsAreConstantWithinATrialWithoutTrackerNoise) {
  SynthOptions options;
  Subject subject = MakeSubject(0, options.seed);
  subject.joint_jitter = 0.0;
  subject.hand_jitter = 0.0;
  for (const auto& motion : kMotions) {
    const Trial t = GenerateTrial(subject, 0, motion, 0, options);
    EXPECT_LT(MeasureTrial(t).bone_length_spread, 1e-9) << motion;
  }
}

TEST(Synth, UntrackedHandsCarryNoJoints) {
  SynthOptions options;
  size_t lost = 0;
  for (const Trial& t : GenerateSubject(1, options))
    for (const Frame& f : t.frames)
      for (Side side : {Side::kLeft, Side::kRight})
        if (!f.Tracked(side)) {
          ++lost;
          EXPECT_TRUE(f.joints.segment<kHandDims>(static_cast<int>(side) * kHandDims).isZero());
        }
  EXPECT_GT(lost, 0u) << "MediaPipe-like tracking loses a few frames";
}

TEST(MinimumJerk, StartsAndEndsAtRestWithAnEarlyVelocityPeak) {
  for (double skew : {0.0, 0.2, 0.4}) {
    EXPECT_DOUBLE_EQ(ReachProgress(0.0, skew), 0.0);
    EXPECT_DOUBLE_EQ(ReachProgress(1.0, skew), 1.0);
    double previous = 0.0, peak_speed = 0.0, peak_at = 0.0;
    constexpr double kStep = 1e-3;
    for (double tau = kStep; tau <= 1.0 + 1e-12; tau += kStep) {
      const double s = ReachProgress(tau, skew);
      EXPECT_GE(s, previous);
      if ((s - previous) / kStep > peak_speed) peak_speed = (s - previous) / kStep, peak_at = tau;
      previous = s;
    }
    if (skew == 0.0) {
      EXPECT_NEAR(peak_at, 0.5, 2 * kStep);
      EXPECT_NEAR(peak_speed, 1.875, 1e-3);  // the minimum-jerk peak, 15/8 of the mean speed
    } else {
      EXPECT_LT(peak_at, 0.47) << "deceleration lasts longer than acceleration";
    }
  }
}

std::vector<Trial> AllTrials(const SynthOptions& options) {
  std::vector<Trial> trials;
  for (int s = 0; s < options.subjects; ++s)
    for (auto& t : GenerateSubject(s, options)) trials.push_back(std::move(t));
  return trials;
}

// The data set summary holds the motor-control facts of DESIGN.md, measured from the trials alone; the
// reference style keeps the ordering "gaze first, then the hand" and straight paths.
TEST(Synth, DatasetSummaryHoldsTheKinematicRanges) {
  SynthOptions options;
  options.styles = "reference";
  const DatasetSummary summary = SummariseDataset(AllTrials(options));
  EXPECT_EQ(summary.trials, 465u);
  EXPECT_EQ(summary.subjects, 15u);
  EXPECT_EQ(summary.trials_per_source.at("synthetic/reference"), 465u);
  constexpr double kFrame = 1.0 / 30.0;  // measurements are quantised to frames
  EXPECT_GE(summary.reach_duration.min, 0.6 - kFrame);
  EXPECT_LE(summary.reach_duration.max, 1.2 + kFrame);
  EXPECT_GE(summary.peak_wrist_speed.min, 0.6 - 0.02);
  EXPECT_LE(summary.peak_wrist_speed.max, 1.2);
  EXPECT_GE(summary.gaze_lead.min, 0.5) << "gaze settles on the target well before contact";
  EXPECT_EQ(summary.gaze_lead.count, summary.trials);
  EXPECT_LE(summary.reaches_without_gaze, summary.reach_duration.count / 100) << "gaze precedes the hand";
  EXPECT_GE(summary.gaze_to_onset.min, 0.0);
  EXPECT_GE(summary.aperture_peak_fraction.median, 0.58);
  EXPECT_LE(summary.aperture_peak_fraction.median, 0.72);
  EXPECT_LT(summary.bone_length_spread.max, 0.005);
  EXPECT_GT(summary.tracked_fraction, 0.9);
  EXPECT_LT(summary.tracked_fraction, 1.0);
  EXPECT_GT(summary.gaze_valid_fraction, 0.9);
  EXPECT_LT(summary.path_bow.median, 0.03);
  EXPECT_LT(summary.peak_fraction.median, 0.46) << "the velocity peak comes early";
}

// The varied style widens what the reference one keeps narrow (docs/synthetic-data.md), within DESIGN.md's
// reach durations and speeds.
TEST(Synth, TheVariedStyleCurvesPathsMovesThePeakAndLetsGazeArriveLate) {
  SynthOptions options;
  options.styles = "reference";
  const DatasetSummary reference = SummariseDataset(AllTrials(options));
  options.styles = "varied";
  const DatasetSummary varied = SummariseDataset(AllTrials(options));
  EXPECT_EQ(varied.trials_per_source.at("synthetic/varied"), 465u);
  constexpr double kFrame = 1.0 / 30.0;
  EXPECT_GE(varied.reach_duration.min, 0.6 - kFrame);
  EXPECT_LE(varied.reach_duration.max, 1.2 + kFrame);
  EXPECT_LE(varied.peak_wrist_speed.max, 1.2);
  EXPECT_GT(varied.path_bow.median, 2 * reference.path_bow.median) << "curved paths";
  EXPECT_GT(varied.peak_fraction.median, reference.peak_fraction.median + 0.04) << "later velocity peaks";
  EXPECT_GT(varied.reaches_without_gaze, varied.reach_duration.count / 10) << "gaze that arrives late";
  EXPECT_GT(varied.gaze_after_onset.count, 0u);
  EXPECT_GT(varied.rest_height.median, reference.rest_height.median + 0.02) << "hands held above the table";
  EXPECT_LT(varied.gaze_valid_fraction, reference.gaze_valid_fraction) << "more blinks";
}

}  // namespace
}  // namespace gazecast::synth
