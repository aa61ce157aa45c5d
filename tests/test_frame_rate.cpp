// A model trained at one frame rate serves streams at any other: the input is resampled to the model's
// rate and the forecast back, the reach tracker's frame counts cover the same time at every rate, and a
// 60 Hz stream gets the forecast its own 30 Hz frames get.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <vector>

#include "device_session.hpp"
#include "gazecast/core/reach_tracker.hpp"
#include "gazecast/core/trial_window.hpp"
#include "gazecast/data/synth/generator.hpp"
#include "gazecast/model/model_file.hpp"
#include "gazecast/predict/frame_rate.hpp"
#include "gazecast/predict/served_predictor.hpp"

namespace gazecast {
namespace {

// Every joint of both hands moving at `velocity`, at time t.
Pose MovingPose(double t, const Eigen::Vector3d& velocity) {
  Pose p;
  for (int j = 0; j < 2 * kJointsPerHand; ++j)
    p.segment<3>(3 * j) = Eigen::Vector3d(0.01 * j, 0.2, 0.1) + velocity * t;
  return p;
}

// Both hands and the gaze moving at `velocity`, one frame every 1/rate.
PredictorInput Moving(int frames, double rate, const Eigen::Vector3d& velocity) {
  PredictorInput input;
  input.frame_rate = rate;
  for (int i = 0; i < frames; ++i) {
    Frame f;
    f.t = 2.0 + i / rate;
    f.joints = MovingPose(f.t, velocity);
    f.tracked[0] = f.tracked[1] = true;
    f.gaze = Eigen::Vector3d(0.3, 0.4, 0) + velocity * f.t;
    f.gaze_valid = true;
    input.frames.push_back(f);
  }
  return input;
}

// The trial at twice its frame rate: its frames, and between each two the midpoint of the hands and gaze
// both have (the earlier frame's otherwise).
Trial Doubled(const Trial& trial) {
  Trial out = trial;
  out.frame_rate = 2 * trial.frame_rate;
  out.contact_frame = 2 * trial.contact_frame;
  out.frames.clear();
  for (size_t i = 0; i < trial.frames.size(); ++i) {
    out.frames.push_back(trial.frames[i]);
    if (i + 1 == trial.frames.size()) break;
    Frame mid = trial.frames[i];
    const Frame& next = trial.frames[i + 1];
    mid.t = 0.5 * (mid.t + next.t);
    for (int s = 0; s < 2; ++s)
      if (mid.tracked[s] && next.tracked[s])
        mid.joints.segment<kHandDims>(s * kHandDims) = 0.5 * mid.joints.segment<kHandDims>(s * kHandDims) +
                                                       0.5 * next.joints.segment<kHandDims>(s * kHandDims);
    if (mid.gaze_valid && next.gaze_valid) mid.gaze = 0.5 * mid.gaze + 0.5 * next.gaze;
    out.frames.push_back(mid);
  }
  return out;
}

TEST(FrameRate, AnInputResampledEndsAtItsNewestFrameAndFollowsItsMotion) {
  const Eigen::Vector3d v(0.3, -0.2, 0.1);
  const PredictorInput fast = Moving(9, 60, v);
  PredictorInput slow;
  ResampleInputInto(fast, 30, &slow);
  ASSERT_EQ(slow.frames.size(), 5u);
  EXPECT_EQ(slow.frame_rate, 30);
  for (int j = 0; j < 5; ++j) {  // every other frame, counted back from the newest
    EXPECT_EQ(slow.frames[j].joints, fast.frames[2 * j].joints);
    EXPECT_NEAR(slow.frames[j].t, fast.frames[2 * j].t, 1e-12);
  }
  PredictorInput finer;  // 1.5 samples a frame: between frames, where a linear motion is exact
  ResampleInputInto(fast, 90, &finer);
  ASSERT_EQ(finer.frames.size(), 13u);
  EXPECT_EQ(finer.frames.back().joints, fast.frames.back().joints);
  for (const Frame& f : finer.frames) {
    EXPECT_LT((f.joints - MovingPose(f.t, v)).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((f.gaze - Eigen::Vector3d(0.3, 0.4, 0) - v * f.t).norm(), 1e-12);
    EXPECT_TRUE(f.tracked[0] && f.tracked[1] && f.gaze_valid);
  }
}

TEST(FrameRate, AHandOrGazeMissingOnOneSideIsTakenFromTheNearerFrame) {
  PredictorInput fast = Moving(3, 30, Eigen::Vector3d(1, 0, 0));
  fast.frames[1].tracked[0] = false;
  fast.frames[1].joints.head<kHandDims>().setZero();
  fast.frames[1].gaze_valid = false;
  PredictorInput out;
  ResampleInputInto(fast, 45, &out);  // samples at input frames 2, 4/3 and 2/3 (newest first)
  ASSERT_EQ(out.frames.size(), 4u);
  EXPECT_FALSE(out.frames[1].tracked[0]);  // at 2/3: frame 1 is nearer, and lost
  EXPECT_EQ(out.frames[1].joints.head<kHandDims>(), fast.frames[1].joints.head<kHandDims>());
  EXPECT_FALSE(out.frames[1].gaze_valid);
  EXPECT_EQ(out.frames[1].gaze, fast.frames[1].gaze);
  EXPECT_TRUE(out.frames[1].tracked[1]);  // the other hand is interpolated
  EXPECT_LT((out.frames[1].joints - MovingPose(out.frames[1].t, Eigen::Vector3d(1, 0, 0)))
                .tail<kHandDims>()
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
  EXPECT_FALSE(out.frames[2].tracked[0]);  // at 4/3: frame 1 again
  EXPECT_TRUE(out.frames[0].tracked[0] && out.frames[3].tracked[0]);
}

TEST(FrameRate, AForecastResampledKeepsItsEndPoseAndItsTimes) {
  const Eigen::Vector3d v(0.5, 0.1, -0.2);
  const double t0 = 2.0;  // the newest input frame's time
  Forecast at30;
  for (int k = 1; k <= 10; ++k) at30.frames.push_back(MovingPose(t0 + k / 30.0, v));
  at30.end_pose = at30.frames.back();
  at30.target_object_id = 3;
  at30.time_to_contact = 10 / 30.0;
  Forecast at60, at25;
  ResampleForecastInto(MovingPose(t0, v), at30, 30, 60, &at60);
  ASSERT_EQ(at60.frames.size(), 20u);
  for (int k = 1; k <= 20; ++k)
    EXPECT_LT((at60.frames[k - 1] - MovingPose(t0 + k / 60.0, v)).cwiseAbs().maxCoeff(), 1e-12) << k;
  EXPECT_EQ(at60.frames.back(), at30.end_pose);
  EXPECT_EQ(at60.end_pose, at30.end_pose);
  EXPECT_EQ(at60.target_object_id, 3);
  EXPECT_EQ(at60.time_to_contact, at30.time_to_contact);
  ResampleForecastInto(MovingPose(t0, v), at30, 30, 25, &at25);
  ASSERT_EQ(at25.frames.size(), 9u);  // 8 1/3 frames of 25 Hz: the last is the end pose
  for (int k = 1; k <= 8; ++k)
    EXPECT_LT((at25.frames[k - 1] - MovingPose(t0 + k / 25.0, v)).cwiseAbs().maxCoeff(), 1e-12) << k;
  EXPECT_EQ(at25.frames.back(), at30.end_pose);
}

TEST(FrameRate, TheTrackersFrameCountsCoverTheSameTimeAtEveryRate) {
  const OnsetConfig at30;
  EXPECT_EQ(AtFrameRate(at30, 30), at30);
  const OnsetConfig at90 = AtFrameRate(at30, 90);
  EXPECT_EQ(at90.frame_rate, 90);
  EXPECT_EQ(at90.speed_smoothing, 3 * at30.speed_smoothing);
  EXPECT_EQ(at90.lookback_frames, 3 * at30.lookback_frames);
  EXPECT_EQ(at90.max_frames, 3 * at30.max_frames);
  EXPECT_EQ(at90.noise_frames, 3 * at30.noise_frames);
  EXPECT_EQ(at90.onset_speed, at30.onset_speed);
  EXPECT_EQ(at90.noise_speed, at30.noise_speed);
  EXPECT_EQ(AtFrameRate(at30, 5).onset_frames, 1);  // never none
  EXPECT_EQ(AtFrameRate(at90, 30), at30);
  EXPECT_THROW(OnsetConfigFromJson({{"frame_rate", 0}}), std::invalid_argument);
}

// The shipped model on trials of 3 subjects it was not trained on, at 30 Hz and doubled to 60 Hz.
TEST(FrameRate, A60HzStreamGetsTheForecastOfItsOwn30HzFrames) {
  const std::shared_ptr<const model::ForecastModel> m =
      model::LoadModelForInference(GAZECAST_SOURCE_DIR "/models/gazecast-default.safetensors");
  ASSERT_EQ(m->frame_rate, 30);
  const NativeRatePredictor served(std::make_unique<ServedPredictor>(m), m->frame_rate);
  const ServedPredictor at_its_rate(m);
  int compared = 0, same_onset = 0, trials = 0;
  for (int subject : {14, 15}) {
    for (const Trial& trial : synth::GenerateSubject(subject, synth::SynthOptions{})) {
      const Trial doubled = Doubled(trial);
      const int onset = DetectedOnset(trial, m->onset);
      if (onset < 0) continue;
      ++trials;
      const int onset60 = DetectedOnset(doubled, m->onset);
      if (std::abs(onset60 - 2 * onset) <= 2) ++same_onset;
      for (int n : {8, 16, 24}) {
        if (onset + n > static_cast<int>(trial.frames.size())) continue;
        const PredictorInput input30 = TrialWindow(trial, onset, n);
        const PredictorInput input60 = TrialWindow(doubled, 2 * onset, 2 * n - 1);  // the same frames' span
        const Forecast a = at_its_rate.Predict(input30);
        EXPECT_EQ(served.Predict(input30).frames, a.frames);  // at its own rate: untouched
        const Forecast b = served.Predict(input60);
        ASSERT_EQ(b.frames.size(), 2 * a.frames.size());
        for (size_t k = 0; k < a.frames.size(); ++k)
          ASSERT_LT((b.frames[2 * k + 1] - a.frames[k]).cwiseAbs().maxCoeff(), 1e-12) << n << " " << k;
        EXPECT_EQ(b.end_pose, a.end_pose);
        EXPECT_EQ(b.target_object_id, a.target_object_id);
        EXPECT_EQ(b.target_probability, a.target_probability);
        ++compared;
      }
    }
  }
  std::cout << compared << " windows of " << trials << " trials, " << same_onset
            << " onsets within 2 frames\n";
  EXPECT_GT(compared, 100);
  // The tracker's counts scaled to 60 Hz find the reach within 2 frames (33 ms) of where it finds it at 30
  // (55 of 62 trials; with the 30 Hz counts unscaled, 1 of 62).
  EXPECT_GE(same_onset, 0.85 * trials) << same_onset << " of " << trials;
}

// A server session at 60 Hz with the default tracker settings cuts the windows DetectedOnset cuts, and a
// device's memory, fed inputs resampled anew each forecast, changes no forecast and is still reused: with a
// forecast every 2 frames the resampled frames fall where the previous input's did.
TEST(FrameRate, AServerSessionAt60HzCutsTrainingsWindowsAndItsMemoryChangesNoForecast) {
  const std::shared_ptr<const model::ForecastModel> m =
      model::LoadModelForInference(GAZECAST_SOURCE_DIR "/models/gazecast-default.safetensors");
  const NativeRatePredictor served(std::make_unique<ServedPredictor>(m), m->frame_rate);
  server::ServerConfig config;
  config.frame_rate = 60;
  std::unique_ptr<ForecastMemory> memory = served.NewMemory();
  const auto* networks = dynamic_cast<const NetworkMemory*>(memory.get());
  ASSERT_NE(networks, nullptr);
  int forecasts = 0;
  for (const Trial& trial : synth::GenerateSubject(13, synth::SynthOptions{})) {
    const Trial doubled = Doubled(trial);
    const int onset = DetectedOnset(doubled, m->onset);
    server::DeviceSession session("glasses-60hz", config);
    session.SetObjects(doubled.objects);
    for (const Frame& f : doubled.frames) session.AddGaze({f.t, f.gaze, f.gaze_valid});
    bool first = true;
    for (const Frame& f : doubled.frames) {
      if (!session.AddHands(f, 0.0)) continue;
      const PredictorInput input = session.BuildInput();
      ASSERT_EQ(input.frame_rate, 60);
      if (first && onset >= 0 && input.frames.front().t <= doubled.frames[doubled.contact_frame].t) {
        EXPECT_EQ(std::lround(input.frames.front().t * 60), onset) << trial.motion;
      }
      first = false;
      const Forecast reusing = served.PredictReusing(input, memory.get()), fresh = served.Predict(input);
      ASSERT_EQ(reusing.frames, fresh.frames) << trial.motion << ", " << input.frames.size() << " frames";
      ASSERT_EQ(reusing.target_probability, fresh.target_probability);
      ++forecasts;
    }
  }
  std::cout << forecasts << " forecasts, " << networks->Reused() << " reused, "
            << networks->PrefixTokensReused() << " prefix tokens reused\n";
  ASSERT_GT(forecasts, 200);
  EXPECT_GT(networks->Reused(), static_cast<uint64_t>(forecasts) / 3);
  EXPECT_GT(networks->PrefixTokensReused(), networks->Computed());
}

// The least input a stream at each rate needs is what resamples to the model's least; a server's batch of
// devices at different rates gets what each would get alone.
TEST(FrameRate, EachRateGetsItsOwnLeastInputAndABatchOfRatesWhatEachGetsAlone) {
  const std::shared_ptr<const model::ForecastModel> m =
      model::LoadModelForInference(GAZECAST_SOURCE_DIR "/models/gazecast-default.safetensors");
  const NativeRatePredictor served(std::make_unique<ServedPredictor>(m), m->frame_rate);
  const std::vector<Trial> trials = synth::GenerateSubject(14, synth::SynthOptions{});
  const Trial& trial = trials[2];
  const int onset = DetectedOnset(trial, m->onset);
  ASSERT_GE(onset, 0);
  EXPECT_EQ(served.MinInputFramesAt(30), served.MinInputFrames());
  for (double rate : {15.0, 60.0, 120.0}) {
    Trial at_rate = trial;  // the frames relabelled: only the count matters here
    at_rate.frame_rate = rate;
    const int least = served.MinInputFramesAt(rate);
    EXPECT_NO_THROW(served.Predict(TrialWindow(at_rate, onset, least))) << rate;
    EXPECT_THROW(served.Predict(TrialWindow(at_rate, onset, least - 1)), std::invalid_argument) << rate;
  }
  EXPECT_EQ(served.MinInputFramesAt(60), 7);
  const Trial doubled = Doubled(trial);
  const std::vector<PredictorInput> inputs = {
      TrialWindow(trial, onset, 12), TrialWindow(doubled, 2 * onset, 24), TrialWindow(trial, onset, 20),
      TrialWindow(doubled, 2 * onset, 9)};
  std::vector<std::unique_ptr<ForecastMemory>> memories;
  std::vector<ForecastRequest> requests;
  for (const PredictorInput& input : inputs) {
    memories.push_back(served.NewMemory());
    requests.push_back({&input, memories.back().get()});
  }
  int results = 0;
  served.PredictEach(requests, [&](size_t i, ForecastResult& result) {
    ASSERT_TRUE(result.error.empty()) << result.error;
    const Forecast alone = served.PredictReusing(inputs[i], served.NewMemory().get());
    EXPECT_EQ(result.forecast.frames, alone.frames) << i;
    EXPECT_EQ(result.forecast.end_pose, alone.end_pose) << i;
    EXPECT_EQ(result.forecast.target_probability, alone.target_probability) << i;
    ++results;
  });
  EXPECT_EQ(results, 4);
}

}  // namespace
}  // namespace gazecast
