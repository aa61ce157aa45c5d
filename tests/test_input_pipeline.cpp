// One input pipeline for training, evaluation and the server: the server's window tokenises to the training
// path's codes and forecasts the same, and a rigid motion of the world frame changes no forecast. (The reach
// tracker that finds the onset for both is tested in test_reach_tracker.cpp.)
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <string>
#include <thread>

#include "device_session.hpp"
#include "gazecast/core/canonical_frame.hpp"
#include "gazecast/core/held_frames.hpp"
#include "gazecast/core/kinematics.hpp"
#include "gazecast/core/reach_tracker.hpp"
#include "gazecast/core/rng.hpp"
#include "gazecast/core/trial_window.hpp"
#include "gazecast/data/synth/generator.hpp"
#include "gazecast/eval/serving_fit.hpp"
#include "gazecast/model/features.hpp"
#include "gazecast/model/model_file.hpp"
#include "gazecast/model/normalizer.hpp"
#include "gazecast/predict/served_predictor.hpp"
#include "gazecast/train/trainer.hpp"

namespace gazecast {
namespace {

std::vector<Trial> Subject(int index) {
  return synth::GenerateSubject(index, synth::SynthOptions{});
}

// A small model trained for a few steps: enough that it is not its initialisation.
std::shared_ptr<model::ForecastModel> TrainedModel() {
  static std::shared_ptr<model::ForecastModel> m = [] {
    model::VqConfig vq;
    vq.width = 16, vq.code_dim = 8, vq.codes = 16, vq.res_depth = 1;
    model::GeneratorConfig gen;
    gen.dim = 16, gen.heads = 2, gen.layers = 1;
    std::shared_ptr<model::ForecastModel> model = model::ForecastModel::Create(vq, gen, 5);
    const auto trials = train::PrepareTrials(Subject(0), model->onset);
    train::TrainOptions o;
    o.vq_steps = o.generator_steps = 30;
    o.vq_batch = o.generator_batch = 4;
    o.vq_window = 32;
    o.warmup_steps = 3;
    train::FitNormalizer(model.get(), trials);
    train::TrainVqVae(model.get(), trials, o);
    train::TrainGenerator(model.get(), trials, {}, o);
    return model;
  }();
  return m;
}

// Applies a yaw about z and a shift to every point of a trial, as the world frame moving would.
Trial Moved(const Trial& trial, double yaw, const Eigen::Vector3d& shift) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  auto move = [&](const Eigen::Vector3d& p) { return Eigen::Vector3d(r * p + shift); };
  Trial out = trial;
  for (auto& o : out.objects)
    for (auto& k : o.keypoints) k = move(k);
  for (auto& f : out.frames) {
    for (int j = 0; j < 2 * kJointsPerHand; ++j)
      if (f.tracked[j / kJointsPerHand]) f.joints.segment<3>(3 * j) = move(f.joints.segment<3>(3 * j));
    if (f.gaze_valid) f.gaze = move(f.gaze);
  }
  return out;
}

double MaxDistance(const Pose& a, const Pose& b) {
  double d = 0;
  for (int j = 0; j < 2 * kJointsPerHand; ++j)
    d = std::max(d, (a.segment<3>(3 * j) - b.segment<3>(3 * j)).norm());
  return d;
}

TEST(CanonicalFrame, AnyYawAndShiftOfTheWorldLeavesCanonicalCoordinatesAlone) {
  const Trial t = Subject(2)[3];
  const PredictorInput window = TrialWindow(t, 10, 20);
  const CanonicalFrame frame = CanonicalFrame::Of(window.frames, window.objects);
  Rng rng(3);
  for (int k = 0; k < 10; ++k) {
    const double yaw = rng.Uniform(-M_PI, M_PI);
    const Eigen::Vector3d shift(rng.Uniform(-3, 3), rng.Uniform(-3, 3), rng.Uniform(-2, 2));
    const PredictorInput moved = TrialWindow(Moved(t, yaw, shift), 10, 20);
    const CanonicalFrame other = CanonicalFrame::Of(moved.frames, moved.objects);
    for (size_t i = 0; i < window.frames.size(); ++i)
      EXPECT_LT(
          MaxDistance(frame.ToCanonical(window.frames[i].joints), other.ToCanonical(moved.frames[i].joints)),
          1e-9);
    const Pose back = other.ToWorld(other.ToCanonical(moved.frames[5].joints));
    EXPECT_LT(MaxDistance(back, moved.frames[5].joints), 1e-9);
  }
}

// The VQ-VAE's input rows are the window's poses normalised per dimension, (pose − mean) / std in double
// rounded to float, then the two tracking flags; rows past the window's end hold its last.
TEST(InputPipeline, PoseFeaturesAreTheWindowsNormalisedPosesAndTrackingFlags) {
  const Trial trial = Subject(1)[0];
  const std::vector<Frame> frames(trial.frames.begin(), trial.frames.begin() + 12);
  const model::CanonicalWindow w = model::MakeCanonicalWindow(frames, trial.objects);
  model::Normalizer n;
  Rng rng(4);
  for (int d = 0; d < kPoseDims; ++d)
    n.pose_mean(d) = rng.Uniform(-0.5, 0.5), n.pose_std(d) = rng.Uniform(0.05, 0.3);
  const int begin = 4, count = 12;
  const model::Mat<float> features = model::PoseFeatures(n, w, begin, count);
  const model::Mat<float> targets = model::PoseTargets(n, w, begin, count);
  ASSERT_EQ(features.rows(), count);
  ASSERT_EQ(features.cols(), model::kPoseFeatureDims);
  for (int i = 0; i < count; ++i) {
    const int r = std::min(begin + i, w.Frames() - 1);
    for (int d = 0; d < kPoseDims; ++d) {
      const float expected = static_cast<float>((w.poses(r, d) - n.pose_mean(d)) / n.pose_std(d));
      ASSERT_EQ(features(i, d), expected) << "row " << i << ", dimension " << d;
      ASSERT_EQ(targets(i, d), expected) << "row " << i << ", dimension " << d;
    }
    EXPECT_EQ(features(i, kPoseDims), static_cast<float>(w.tracked(r, 0)));
    EXPECT_EQ(features(i, kPoseDims + 1), static_cast<float>(w.tracked(r, 1)));
  }
}

// A window made into one that held a longer window of another scene is the fresh window, and so are its
// features, also where they ask for rows past the window's end (which hold its last row, not the rows kept);
// a hand never tracked and gaze never valid are zeros there, not what the rows held before.
TEST(InputPipeline, AWindowMadeIntoAUsedOneEqualsAFreshOne) {
  const std::vector<Trial> trials = Subject(5);
  const model::Normalizer& n = TrainedModel()->normalizer;
  const PredictorInput longer = TrialWindow(trials[0], DetectedOnset(trials[0], OnsetConfig{}), 44);
  PredictorInput shorter = TrialWindow(trials[1], DetectedOnset(trials[1], OnsetConfig{}), 12);
  shorter.objects.pop_back();  // another scene, with fewer objects
  for (Frame& f : shorter.frames) f.tracked[0] = false, f.gaze_valid = false;  // zeros, not the rows kept
  model::CanonicalWindow into = model::MakeCanonicalWindow(longer.frames, longer.objects);
  model::MakeCanonicalWindowInto(shorter.frames, shorter.objects, &into);
  const model::CanonicalWindow fresh = model::MakeCanonicalWindow(shorter.frames, shorter.objects);
  ASSERT_EQ(into.Frames(), 12);
  EXPECT_EQ(into.poses.rows(), 44) << "the rows are kept";
  EXPECT_EQ(into.poses.topRows(12), fresh.poses);
  EXPECT_EQ(into.gaze.topRows(12), fresh.gaze);
  EXPECT_EQ(into.tracked.topRows(12), fresh.tracked);
  EXPECT_EQ(into.gaze_valid.head(12), fresh.gaze_valid);
  EXPECT_EQ(into.objects, fresh.objects);
  const Eigen::Vector3d point(0.3, -0.2, 0.9);
  EXPECT_EQ(into.frame.ToCanonical(point), fresh.frame.ToCanonical(point));
  EXPECT_EQ(model::PoseFeatures(n, into, 4, 16), model::PoseFeatures(n, fresh, 4, 16));
  EXPECT_EQ(model::GazeFeatures(n, into, 4, 4), model::GazeFeatures(n, fresh, 4, 4));
  EXPECT_EQ(model::ObjectFeatures(n, into), model::ObjectFeatures(n, fresh));
}

TEST(InputPipeline, TheServerSessionCutsAndTokenisesLikeTraining) {
  const auto m = TrainedModel();
  const LearnedPredictor learned(m);
  server::ServerConfig config;  // the tracker settings training used
  ASSERT_EQ(config.onset, m->onset);
  int compared = 0;
  for (const Trial& trial : Subject(3)) {
    const int onset = DetectedOnset(trial, m->onset);
    ASSERT_GE(onset, 0);
    server::DeviceSession session("glasses-01", config);
    session.SetObjects(trial.objects);
    for (const Frame& f : trial.frames) session.AddGaze({f.t, f.gaze, f.gaze_valid});  // gaze at frame times
    for (const Frame& f : trial.frames) {
      if (!session.AddHands(f, 0.0)) continue;
      const PredictorInput live = session.BuildInput();
      const int n = static_cast<int>(live.frames.size());
      // The same window: it starts at the training path's onset and holds the same frames.
      const PredictorInput offline = TrialWindow(trial, onset, n);
      ASSERT_EQ(live.objects.size(), offline.objects.size());
      ASSERT_EQ(static_cast<int>(std::lround(live.frames.front().t * trial.frame_rate)), onset)
          << trial.motion;
      for (int i = 0; i < n; ++i) {
        ASSERT_EQ(live.frames[i].joints, offline.frames[i].joints) << trial.motion << " frame " << i;
        ASSERT_EQ(live.frames[i].gaze_valid, offline.frames[i].gaze_valid);
        ASSERT_LT((live.frames[i].gaze - offline.frames[i].gaze).norm(), 1e-12);
      }
      // The same codes as the training sequence from that onset, and the same forecast.
      const LearnedForecast a = learned.Run(live), b = learned.Run(offline);
      const train::TokenSequence sequence = train::Tokenise(*m, trial, onset);
      for (size_t c = 0; c < a.codes.input_codes.size() && c < sequence.codes.size(); ++c)
        ASSERT_EQ(a.codes.input_codes[c], sequence.codes[c]) << trial.motion << " code " << c;
      ASSERT_EQ(a.codes.input_codes, b.codes.input_codes);
      ASSERT_EQ(a.codes.predicted_codes, b.codes.predicted_codes);
      ASSERT_EQ(a.forecast.frames.size(), b.forecast.frames.size());
      for (size_t k = 0; k < a.forecast.frames.size(); ++k)
        ASSERT_LT(MaxDistance(a.forecast.frames[k], b.forecast.frames[k]), 1e-9);
      ++compared;
    }
  }
  EXPECT_GT(compared, 100);
}

// One memory per device, as the server keeps it, across trial after trial: every forecast equals the one
// made without it to the bit, the networks ran only for inputs they had not just seen (a new whole code
// observed, a new scene), and the transformer read again only the tokens it had not read for the previous
// forecast.
void ExpectMemoryChangesNoForecast(const ServedPredictor& served) {
  server::ServerConfig config;
  ASSERT_GT(config.forecast_every_frames % model::kFramesPerCode, 0);  // so some forecasts see no new code
  std::unique_ptr<ForecastMemory> memory = served.NewMemory();
  const auto* networks = dynamic_cast<const NetworkMemory*>(memory.get());
  ASSERT_NE(networks, nullptr);
  int forecasts = 0;
  for (const Trial& trial : Subject(6)) {
    server::DeviceSession session("glasses-01", config);
    session.SetObjects(trial.objects);
    for (const Frame& f : trial.frames) session.AddGaze({f.t, f.gaze, f.gaze_valid});
    for (const Frame& f : trial.frames) {
      if (!session.AddHands(f, 0.0)) continue;
      const PredictorInput input = session.BuildInput();
      const Forecast reusing = served.PredictReusing(input, memory.get()), fresh = served.Predict(input);
      ASSERT_EQ(reusing.frames.size(), fresh.frames.size()) << trial.motion;
      for (size_t k = 0; k < fresh.frames.size(); ++k)
        ASSERT_EQ(reusing.frames[k], fresh.frames[k])
            << trial.motion << ", " << input.frames.size() << " frames";
      ASSERT_EQ(reusing.target_object_id, fresh.target_object_id);
      ASSERT_EQ(reusing.target_probability, fresh.target_probability);
      ASSERT_EQ(reusing.out_of_distribution, fresh.out_of_distribution);
      ++forecasts;
    }
  }
  ASSERT_GT(forecasts, 200);
  EXPECT_EQ(networks->Reused() + networks->Computed(), static_cast<uint64_t>(forecasts));
  // Forecasting every 2 frames, every other forecast has no new code to see.
  EXPECT_GT(networks->Reused(), static_cast<uint64_t>(forecasts) / 3);
  EXPECT_GT(networks->Computed(), static_cast<uint64_t>(forecasts) / 3);
  EXPECT_GT(networks->PrefixTokensReused(), networks->Computed());  // more than one token per computed input
  // A frozen encoder encodes again only the frames after those the previous input had: at least a code's
  // four frames per computed input.
  std::cout << networks->EncodedFramesReused() << " encoded frames reused over " << networks->Computed()
            << " computed inputs\n";
  if (served.Model().vqvae->arena().Frozen())
    EXPECT_GT(networks->EncodedFramesReused(), 4 * networks->Computed());
  else
    EXPECT_EQ(networks->EncodedFramesReused(), 0u);
}

TEST(InputPipeline, ADevicesMemoryChangesNoForecastOfASmallModel) {
  ExpectMemoryChangesNoForecast(ServedPredictor(TrainedModel()));
}

// The shipped model's products are large enough for Eigen to take other paths than the small model's.
TEST(InputPipeline, ADevicesMemoryChangesNoForecastOfTheShippedModel) {
  ExpectMemoryChangesNoForecast(ServedPredictor(std::shared_ptr<const model::ForecastModel>(
      model::LoadModelForInference(GAZECAST_SOURCE_DIR "/models/gazecast-default.safetensors"))));
}

// Several devices' forecasts asked at once, as a server worker asks for a batch, each device with its own
// memory: every one equals the forecast that device gets alone to the bit, while devices' reaches end at
// different times, and an input too short to forecast fails alone, with no frames.
TEST(InputPipeline, SeveralDevicesForecastTogetherExactlyAsEachAlone) {
  const ServedPredictor served(std::shared_ptr<const model::ForecastModel>(
      model::LoadModelForInference(GAZECAST_SOURCE_DIR "/models/gazecast-default.safetensors")));
  server::ServerConfig config;
  const std::vector<Trial> trials = Subject(6);
  constexpr size_t kDevices = 5, kRounds = 3;  // each device plays a trial per round
  ASSERT_GE(trials.size(), kDevices * kRounds);
  std::vector<std::unique_ptr<ForecastMemory>> together, alone;
  for (size_t d = 0; d < kDevices; ++d)
    together.push_back(served.NewMemory()), alone.push_back(served.NewMemory());
  PredictorInput too_short = TrialWindow(trials[0], 0, 8);
  too_short.frames.resize(1);
  int batches = 0, compared = 0;
  size_t largest = 0;
  for (size_t round = 0; round < kRounds; ++round) {
    std::vector<std::vector<PredictorInput>> due(kDevices);  // each device's inputs in order
    for (size_t d = 0; d < kDevices; ++d) {
      const Trial& trial = trials[round * kDevices + d];
      server::DeviceSession session("glasses-" + std::to_string(d), config);
      session.SetObjects(trial.objects);
      for (const Frame& f : trial.frames) session.AddGaze({f.t, f.gaze, f.gaze_valid});
      for (const Frame& f : trial.frames)
        if (session.AddHands(f, 0.0)) due[d].push_back(session.BuildInput());
    }
    // Batch k holds the k-th forecast of each device that has one: devices drop out as their reaches end.
    for (size_t k = 0;; ++k) {
      std::vector<ForecastRequest> requests;
      std::vector<size_t> devices;
      for (size_t d = 0; d < kDevices; ++d)
        if (k < due[d].size()) requests.push_back({&due[d][k], together[d].get()}), devices.push_back(d);
      if (requests.empty()) break;
      const size_t n = requests.size();
      requests.insert(requests.begin() + static_cast<long>(n / 2), {&too_short, nullptr});
      std::vector<ForecastResult> results(requests.size());
      std::vector<int> given(requests.size(), 0);
      // Copied, not taken: what a result leaves in the predictor's storage must not reach another.
      served.PredictEach(requests,
                         [&](size_t i, const ForecastResult& r) { results.at(i) = r, ++given.at(i); });
      ASSERT_EQ(given, std::vector<int>(requests.size(), 1)) << "each result once";
      for (size_t r = 0, i = 0; r < results.size(); ++r) {
        if (requests[r].input == &too_short) {
          EXPECT_NE(results[r].error.find("input frames"), std::string::npos) << results[r].error;
          EXPECT_TRUE(results[r].forecast.frames.empty()) << "a failed result with another's frames";
          continue;
        }
        ASSERT_EQ(results[r].error, "");
        const Forecast& f = results[r].forecast;
        const Forecast own = served.PredictReusing(*requests[r].input, alone[devices[i]].get());
        ASSERT_EQ(f.frames.size(), own.frames.size());
        for (size_t j = 0; j < f.frames.size(); ++j)
          ASSERT_EQ(f.frames[j], own.frames[j]) << "device " << devices[i] << ", frame " << j;
        ASSERT_EQ(f.target_object_id, own.target_object_id);
        ASSERT_EQ(f.target_probability, own.target_probability);
        ASSERT_EQ(f.time_to_contact, own.time_to_contact);
        ++compared, ++i;
      }
      largest = std::max(largest, n);
      ++batches;
    }
  }
  std::cout << compared << " forecasts in " << batches << " batches, at most " << largest << " devices\n";
  EXPECT_GT(compared, 150);
  EXPECT_EQ(largest, kDevices);
  EXPECT_GT(batches, 20);
}

TEST(InputPipeline, ARigidMotionOfTheWorldChangesNoForecast) {
  const auto m = TrainedModel();
  const ServedPredictor served(m);
  const LearnedPredictor learned(m);
  Rng rng(17);
  int compared = 0;
  for (const Trial& trial : Subject(4)) {
    if (compared >= 60) break;
    const double yaw = rng.Uniform(-M_PI, M_PI);
    const Eigen::Vector3d shift(rng.Uniform(-2, 2), rng.Uniform(-2, 2),
                                rng.Uniform(-1, 1));  // any table height
    const Trial moved = Moved(trial, yaw, shift);
    const int onset = DetectedOnset(trial, m->onset);
    ASSERT_EQ(DetectedOnset(moved, m->onset), onset);
    const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (int n : {8, 16, 24}) {
      for (const Predictor* p :
           {static_cast<const Predictor*>(&served), static_cast<const Predictor*>(&learned)}) {
        const Forecast a = p->Predict(TrialWindow(trial, onset, n)),
                       b = p->Predict(TrialWindow(moved, onset, n));
        ASSERT_EQ(a.frames.size(), b.frames.size());
        EXPECT_EQ(a.target_object_id, b.target_object_id);
        EXPECT_NEAR(a.target_probability, b.target_probability, 1e-6);
        for (size_t k = 0; k < a.frames.size(); ++k) {
          Pose mapped;
          for (int j = 0; j < 2 * kJointsPerHand; ++j)
            mapped.segment<3>(3 * j) = r * a.frames[k].segment<3>(3 * j) + shift;
          ASSERT_LT(MaxDistance(mapped, b.frames[k]), 1e-4)
              << p->Variant() << " " << n << " frames, frame " << k;
        }
      }
      ++compared;
    }
  }
  EXPECT_GE(compared, 60);
}

TEST(ServedBlend, MovesFromTheNearWeightsToTheFarOnesOverTheRamp) {
  constexpr int kCv = static_cast<int>(model::Component::kConstantVelocity),
                kReach = static_cast<int>(model::Component::kGazeReach);
  model::BlendSchedule schedule;
  schedule.near[kCv] = 1.0;
  schedule.far[kReach] = 1.0;
  schedule.ramp_frames = 4;
  ServedParts parts;
  parts.forecasts[kCv].frames.assign(3, Pose::Constant(0.1));  // held at its end after frame 2
  parts.forecasts[kReach].frames.assign(10, Pose::Constant(0.5));
  const Forecast f = Blend(parts, schedule, {}, 30.0);
  ASSERT_EQ(f.frames.size(), 10u);  // as long as the forecasts with a far weight
  const double expected[] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5};
  for (size_t k = 0; k < f.frames.size(); ++k)
    EXPECT_NEAR(f.frames[k](0), expected[k], 1e-12) << "frame " << k;
  EXPECT_NEAR(f.time_to_contact, 10 / 30.0, 1e-12);

  schedule.ramp_frames = 0;  // the far weights throughout
  EXPECT_NEAR(Blend(parts, schedule, {}, 30.0).frames[0](0), 0.5, 1e-12);
}

// The served forecast takes the known-label cell when the grasp offsets hold the gazed object's label, the
// unknown-label one otherwise: here the gaze reach alone and constant velocity alone.
TEST(ServedBlend, TheGazedObjectsLabelPicksTheKnownOrTheUnknownLabelCell) {
  model::VqConfig vq;
  vq.width = 16, vq.code_dim = 8, vq.codes = 16, vq.res_depth = 1;
  model::GeneratorConfig gen;
  gen.dim = 16, gen.heads = 2, gen.layers = 1;
  std::shared_ptr<model::ForecastModel> m = model::ForecastModel::Create(vq, gen, 5);
  model::ServingParams& serving = m->serving;
  serving.fitted = true;
  serving.ood_threshold_m = 1e9;
  model::BlendSchedule velocity, reach;
  velocity.near[static_cast<int>(model::Component::kConstantVelocity)] = 1;
  reach.near[static_cast<int>(model::Component::kGazeReach)] = 1;
  velocity.far = velocity.near, reach.far = reach.near;
  serving.schedules.assign(serving.length_edges.size(), {});
  for (auto& bucket : serving.schedules)
    for (auto& agreement : bucket)
      for (auto& by_known : agreement) by_known = {velocity, reach};
  const Trial trial = Subject(4).front();
  const PredictorInput input = TrialWindow(trial, DetectedOnset(trial, m->onset), 12);
  const SceneObject* gazed = GazedObject(input.frames, input.objects);
  ASSERT_NE(gazed, nullptr);
  const ConstantVelocityPredictor cv(m->max_horizon_frames);
  const MinJerkReachPredictor gaze_reach(m->max_horizon_frames, serving.reach_peak_speed, 0.3,
                                         /*observed_timing=*/false, {}, StartVelocity::kFittedAtNewest);
  const auto expect_frames = [&](const Forecast& got, const Forecast& want, const char* what) {
    ASSERT_EQ(got.frames.size(), want.frames.size()) << what;
    for (size_t k = 0; k < got.frames.size(); ++k)
      ASSERT_LT(MaxDistance(got.frames[k], want.frames[k]), 1e-12) << what;
  };
  expect_frames(ServedPredictor(m).Predict(input), cv.Predict(input), "label unknown");
  serving.grasp_offsets.by_label[gazed->label] = GraspOffset::Zero();
  expect_frames(ServedPredictor(m).Predict(input), gaze_reach.Predict(input), "label known");
}

void ExpectSameForecast(const Forecast& got, const Forecast& want, const std::string& what) {
  ASSERT_EQ(got.frames.size(), want.frames.size()) << what;
  for (size_t k = 0; k < got.frames.size(); ++k)
    ASSERT_EQ(got.frames[k], want.frames[k]) << what << ", frame " << k;
  EXPECT_EQ(got.end_pose, want.end_pose) << what;
  EXPECT_EQ(got.target_object_id, want.target_object_id) << what;
  EXPECT_EQ(got.target_probability, want.target_probability) << what;
  EXPECT_EQ(got.time_to_contact, want.time_to_contact) << what;
  EXPECT_EQ(got.moving_hand, want.moving_hand) << what;
  EXPECT_EQ(got.out_of_distribution, want.out_of_distribution) << what;
}

// A forecast that holds frames and fields of another, as a thread's recycled forecasts do.
Forecast UsedForecast() {
  Forecast used;
  used.frames.assign(70, Pose::Constant(3.0));
  used.end_pose = Pose::Constant(-3.0);
  used.target_object_id = 5, used.target_probability = 0.7, used.time_to_contact = 9.0;
  used.moving_hand = Side::kLeft, used.out_of_distribution = true;
  return used;
}

// The rules made into a used forecast give their fresh forecast: with gaze on an object and without.
TEST(RuleForecasts, MadeIntoAUsedForecastTheyEqualTheirFreshForecast) {
  const Trial trial = Subject(4).front();
  PredictorInput gazing = TrialWindow(trial, DetectedOnset(trial, OnsetConfig{}), 12), blind = gazing;
  for (Frame& f : blind.frames) f.gaze_valid = false;
  const ConstantVelocityPredictor cv(45);
  const MinJerkReachPredictor reach(45, 0.85, 0.3, /*observed_timing=*/true);
  for (const PredictorInput* input : {&gazing, &blind}) {
    const std::string what = input == &gazing ? "gaze on an object" : "no gaze";
    Forecast into = UsedForecast();
    cv.PredictInto(*input, &into);
    ExpectSameForecast(into, cv.Predict(*input), "constant velocity, " + what);
    into = UsedForecast();
    reach.PredictHeldInto(*input, HeldLastTracked(input->frames), &into);
    ExpectSameForecast(into, reach.Predict(*input), "minimum-jerk reach, " + what);
  }
}

// The served predictor blends from parts and a window its thread keeps for the next forecast: a forecast made
// after others, longer and shorter, with and without gaze, alone or through a device's memory, equals the
// one a fresh thread makes, to the bit.
TEST(ServedBlend, AForecastAfterOthersEqualsTheOneOfAFreshThread) {
  const ServedPredictor served(std::shared_ptr<const model::ForecastModel>(
      model::LoadModelForInference(GAZECAST_SOURCE_DIR "/models/gazecast-default.safetensors")));
  std::vector<PredictorInput> inputs;
  const std::vector<Trial> trials = Subject(9);
  for (size_t t = 0; t < 4; ++t) {
    const int onset = DetectedOnset(trials[t], served.Model().onset);
    for (int n : {44, 8, 24}) inputs.push_back(TrialWindow(trials[t], onset, n));
    PredictorInput blind = inputs.back();
    for (Frame& f : blind.frames) f.gaze_valid = false;
    inputs.push_back(blind);
  }
  for (size_t i = 0; i < inputs.size(); ++i) {
    const Forecast after_others = served.Predict(inputs[i]);
    Forecast on_a_fresh_thread;
    std::thread([&] { on_a_fresh_thread = served.Predict(inputs[i]); }).join();
    ExpectSameForecast(
        after_others, on_a_fresh_thread,
        "input " + std::to_string(i) + ", " + std::to_string(inputs[i].frames.size()) + " frames");
  }
  // A reach through a device's memory, alone, in batches with another device, as a lone request whose sink
  // forecasts another device on the same thread, and in batches whose sink forecasts a batch of two more
  // devices on the same thread, after all of the above, against the same reach on a fresh thread with a
  // fresh memory.
  const int onset = DetectedOnset(trials[5], served.Model().onset);
  std::vector<PredictorInput> reach;
  for (int n = 8; n <= 44; n += 2) reach.push_back(TrialWindow(trials[5], onset, n));
  enum class Asked { kAlone, kInBatches, kAsALoneRequest, kInNestedBatches };
  std::vector<Forecast> alone, batched, lone, nested, fresh, from_the_sink;
  std::vector<std::array<Forecast, 2>> from_the_nested_batch;
  const auto play = [&](std::vector<Forecast>* out, Asked asked) {
    const std::unique_ptr<ForecastMemory> memory = served.NewMemory(), other = served.NewMemory(),
                                          third = served.NewMemory(), fourth = served.NewMemory();
    for (const PredictorInput& input : reach) {
      if (asked == Asked::kAlone) {
        out->push_back(served.PredictReusing(input, memory.get()));
      } else if (asked == Asked::kAsALoneRequest) {
        served.PredictEach({{&input, memory.get()}}, [&](size_t, ForecastResult& r) {
          out->push_back(std::move(r.forecast));
          from_the_sink.push_back(served.PredictReusing(inputs[0], other.get()));
        });
      } else {
        const std::vector<ForecastRequest> requests = {{&inputs[0], other.get()}, {&input, memory.get()}};
        served.PredictEach(requests, [&](size_t i, ForecastResult& r) {
          if (i == 1) out->push_back(std::move(r.forecast));
          if (i != 0 || asked != Asked::kInNestedBatches) return;
          std::array<Forecast, 2>& two = from_the_nested_batch.emplace_back();
          served.PredictEach({{&inputs[1], third.get()}, {&inputs[2], fourth.get()}},
                             [&](size_t j, ForecastResult& s) { two.at(j) = std::move(s.forecast); });
        });
      }
    }
  };
  play(&alone, Asked::kAlone);
  play(&batched, Asked::kInBatches);
  play(&lone, Asked::kAsALoneRequest);
  play(&nested, Asked::kInNestedBatches);
  std::array<Forecast, 3> first_alone;
  std::thread([&] {
    play(&fresh, Asked::kAlone);
    for (size_t i = 0; i < first_alone.size(); ++i) first_alone[i] = served.Predict(inputs[i]);
  }).join();
  ASSERT_EQ(alone.size(), reach.size());
  ASSERT_EQ(batched.size(), reach.size());
  ASSERT_EQ(lone.size(), reach.size());
  ASSERT_EQ(nested.size(), reach.size());
  ASSERT_EQ(fresh.size(), reach.size());
  ASSERT_EQ(from_the_sink.size(), reach.size());
  ASSERT_EQ(from_the_nested_batch.size(), reach.size());
  for (size_t i = 0; i < reach.size(); ++i) {
    const std::string what = std::to_string(reach[i].frames.size()) + " frames through a memory";
    ExpectSameForecast(alone[i], fresh[i], what);
    ExpectSameForecast(batched[i], fresh[i], what + ", in batches");
    ExpectSameForecast(lone[i], fresh[i], what + ", as a lone request");
    ExpectSameForecast(nested[i], fresh[i], what + ", in batches whose sink forecasts a batch");
    ExpectSameForecast(from_the_sink[i], first_alone[0], what + ", the sink's own forecast");
    for (size_t j = 0; j < 2; ++j)
      ExpectSameForecast(from_the_nested_batch[i][j], first_alone[j + 1],
                         what + ", the sink's batch, device " + std::to_string(j));
  }
}

TEST(ServedBlend, AModelFileFromBeforeSchedulesKeepsOneSetOfWeightsForEveryFrame) {
  model::ServingParams written;
  written.fitted = true;
  written.schedules.assign(written.length_edges.size(), {});
  written.schedules[2][1][0][1] = {{0.5, 0.5, 0, 0, 0}, {0.2, 0.8, 0, 0, 0}, 8};
  nlohmann::json j = model::ToJson(written);
  // and from before the cells of known grasp labels: one cell for both
  for (auto& cell : j.at("cells"))
    cell.erase("near_weights"), cell.erase("ramp_frames"), cell.erase("grasp_label_known");
  const model::ServingParams p = model::ServingParamsFromJson(j);
  for (const auto& bucket : p.schedules)
    for (const auto& agreement : bucket)
      for (const auto& by_known : agreement)
        for (const model::BlendSchedule& s : by_known) {
          EXPECT_EQ(s.ramp_frames, 0);
          EXPECT_EQ(s.near, s.far);
        }
  for (int known = 0; known < 2; ++known)
    EXPECT_EQ(p.schedules[2][1][0][known].far, (model::BlendWeights{0.2, 0.8, 0, 0, 0}));
  j.at("cells").at(0)["ramp_frames"] = -1;
  EXPECT_THROW(model::ServingParamsFromJson(j), std::invalid_argument);
}

// A fit with few lengths and a coarse grid: the tests are of the cells, not of the fit's precision.
eval::ServingFitOptions SmallFit() {
  eval::ServingFitOptions options;
  options.input_frames = {8, 12, 16, 20, 24};
  options.min_cell_windows = 10;
  options.weight_step = 0.25;
  return options;
}

TEST(ServingFit, FitsEveryCellWithConvexWeightsNoWorseThanItsRuleOnTheValidationTrials) {
  const auto m = TrainedModel();
  const eval::ServingFitOptions options = SmallFit();
  std::vector<Trial> validation;  // a label is known to a subject's windows by the other subjects' reaches
  for (int subject = 5; subject < 8; ++subject)
    for (Trial& t : Subject(subject)) validation.push_back(std::move(t));
  const model::ServingParams p = eval::FitServing(*m, validation, options);
  ASSERT_TRUE(p.fitted);
  ASSERT_EQ(p.schedules.size(), p.length_edges.size());
  for (const auto& bucket : p.schedules)
    for (const auto& agreement : bucket)
      for (int ood = 0; ood < 2; ++ood)
        for (const model::BlendSchedule& s : agreement[ood]) {
          EXPECT_GE(s.ramp_frames, 0);
          for (const model::BlendWeights& w : {s.near, s.far}) {
            double sum = 0;
            for (int c = 0; c < model::kComponents; ++c) {
              EXPECT_GE(w[c], 0.0);
              sum += w[c];
            }
            EXPECT_NEAR(sum, 1.0, 1e-9);
            if (ood == 1) {  // out of distribution: no network's forecast
              EXPECT_EQ(w[static_cast<int>(model::Component::kLearned)], 0.0);
              EXPECT_EQ(w[static_cast<int>(model::Component::kLearnedReach)], 0.0);
              EXPECT_EQ(w[static_cast<int>(model::Component::kGoalReach)], 0.0);
            }
          }
        }
  EXPECT_GT(p.ood_threshold_m, 0.0);
  EXPECT_EQ(p.calibration.size(), 6u);
  ASSERT_TRUE(p.grasp_offsets.overall.has_value());  // a subject's reaches are enough for every object's
  EXPECT_EQ(model::ServingParamsFromJson(model::ToJson(p)).grasp_offsets.overall, p.grasp_offsets.overall);
  int fitted_cells = 0, known_label_cells = 0;
  for (const auto& cell : p.fit.at("cells")) {
    if (cell.at("length_bucket") == p.LengthBucket(32)) {  // no window of 32 frames or more: its neighbours'
      EXPECT_EQ(cell.at("fitted_on"), "nearest length buckets") << cell.dump();
    }
    if (cell.at("fitted_on") != "cell") continue;
    ++fitted_cells;
    known_label_cells += cell.at("grasp_label_known").get<bool>();
    EXPECT_LE(cell.at("error_m").get<double>(), cell.at("rule_error_m").get<double>() + 1e-12) << cell.dump();
  }
  EXPECT_GT(fitted_cells, 0);
  EXPECT_GT(known_label_cells, 0) << p.fit.dump();
}

// With one validation subject no label is known without that subject's own reaches, yet the served model
// knows the labels (it keeps every reach): its known-label cells must be the unknown-label ones, not the
// rule.
TEST(ServingFit, KnownLabelCellsWithoutWindowsTakeTheUnknownLabelWeights) {
  const auto m = TrainedModel();
  const eval::ServingFitOptions options = SmallFit();
  const model::ServingParams p = eval::FitServing(*m, Subject(5), options);
  ASSERT_FALSE(p.grasp_offsets.by_label.empty());
  int fitted_cells = 0;
  for (const auto& bucket : p.schedules)
    for (int a = 0; a < model::kAgreements; ++a)
      for (const auto& by_known : bucket[a]) {
        EXPECT_EQ(by_known[1], by_known[0]);
        fitted_cells += !(by_known[1] == model::RuleSchedule(static_cast<model::GazeAgreement>(a)));
      }
  EXPECT_GT(fitted_cells, 0);
}

// The networks' training trials feed the grasp offsets too: with them one validation subject's labels stay
// known without its own reaches, and its known-label cells are fitted on their own windows.
TEST(ServingFit, TrainingReachesKeepLabelsKnownWithOneValidationSubject) {
  const auto m = TrainedModel();
  const eval::ServingFitOptions options = SmallFit();
  const std::vector<Trial> validation = Subject(5);
  std::vector<Trial> training;
  for (int subject = 6; subject < 8; ++subject)
    for (Trial& t : Subject(subject)) training.push_back(std::move(t));
  const model::ServingParams p = eval::FitServing(*m, validation, options, training);
  EXPECT_GT(p.fit.at("grasp_offset_trials").get<size_t>(), validation.size());
  EXPECT_LE(p.fit.at("grasp_offset_trials").get<size_t>(), validation.size() + training.size());
  int known_label_cells = 0, differing = 0;
  for (const auto& cell : p.fit.at("cells"))
    known_label_cells += cell.at("grasp_label_known").get<bool>() && cell.at("fitted_on") == "cell";
  for (const auto& bucket : p.schedules)
    for (const auto& agreement : bucket)
      for (const auto& by_known : agreement) differing += !(by_known[1] == by_known[0]);
  EXPECT_GT(known_label_cells, 0) << p.fit.dump();
  EXPECT_GT(differing, 0);

  // The subject's own reaches among the training trials still do not make its labels known to it.
  const model::ServingParams own = eval::FitServing(*m, validation, options, Subject(5));
  for (const auto& cell : own.fit.at("cells"))
    EXPECT_FALSE(cell.at("grasp_label_known").get<bool>() && cell.at("fitted_on") == "cell") << cell.dump();
  for (const auto& bucket : own.schedules)
    for (const auto& agreement : bucket)
      for (const auto& by_known : agreement) EXPECT_EQ(by_known[1], by_known[0]);
}

}  // namespace
}  // namespace gazecast
