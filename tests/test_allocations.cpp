// Heap allocations of the forecast path, counted by the program's own malloc (bench/allocation_count.hpp).
// Not counted in a sanitizer build, whose runtime owns malloc: the tests skip there.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "allocation_count.hpp"
#include "device_session.hpp"
#include "forecast_workers.hpp"
#include "gazecast/core/function_ref.hpp"
#include "gazecast/core/held_frames.hpp"
#include "gazecast/core/nested_scratch.hpp"
#include "gazecast/core/reach_tracker.hpp"
#include "gazecast/core/rng.hpp"
#include "gazecast/core/trial_window.hpp"
#include "gazecast/data/synth/generator.hpp"
#include "gazecast/dds/convert.hpp"
#include "gazecast/model/conv1d.hpp"
#include "gazecast/model/generator.hpp"
#include "gazecast/model/goal_net.hpp"
#include "gazecast/model/model_file.hpp"
#include "gazecast/model/resblock.hpp"
#include "gazecast/model/serving.hpp"
#include "gazecast/model/vq_codec.hpp"
#include "gazecast/model/vqvae.hpp"
#include "gazecast/predict/min_jerk_reach.hpp"
#include "gazecast/predict/reach_timing.hpp"
#include "gazecast/predict/served_predictor.hpp"

namespace {

using namespace gazecast;

// Allocations made by `f`, or nothing where they are not counted.
template <class F>
std::optional<uint64_t> AllocationsOf(F&& f) {
  const auto before = bench::AllocationsSoFar();
  f();
  const auto after = bench::AllocationsSoFar();
  if (!before || !after) return std::nullopt;
  return after->allocations - before->allocations;
}

// A FunctionRef calls the caller's callable itself (what the call changes in it stays changed) and takes a
// lambda with more captures than std::function holds without allocating, where std::function allocates.
TEST(Allocations, AFunctionRefCallsTheCallersCallableAndAllocatesNothing) {
  int calls = 0;
  const std::array<double, 4> weights = {1, 0, 0, 0};  // more than std::function holds in itself
  auto count = [&calls, weights](int by) { return calls += by * static_cast<int>(weights[0]); };
  const auto call = [](FunctionRef<int(int)> f) { return f(2); };
  const auto by_reference = AllocationsOf([&] { EXPECT_EQ(call(count), 2); });
  const auto as_function = AllocationsOf([&] {
    const std::function<int(int)> f = count;
    EXPECT_EQ(f(2), 4);
  });
  if (!by_reference) GTEST_SKIP() << "allocations are not counted in this build";
  EXPECT_EQ(calls, 4);
  EXPECT_EQ(*by_reference, 0u);
  EXPECT_GE(*as_function, 1u) << "std::function held this lambda without allocating: the test shows nothing";
}

// Each depth of entry has its own T, the same at that depth from call to call, made once.
struct ScratchOfThisTest {
  std::vector<int> values;
};
TEST(Allocations, NestedScratchKeepsOneTPerDepthOfEntry) {
  const auto enter = [](int depth, auto& self, std::vector<ScratchOfThisTest*>* seen) -> void {
    const NestedScratch<ScratchOfThisTest> mine;
    seen->push_back(&*mine);
    mine->values.assign(64, depth);
    if (depth < 2) self(depth + 1, self, seen);
    EXPECT_EQ(std::count(mine->values.begin(), mine->values.end(), depth), 64)
        << "a deeper entry wrote into depth " << depth;
  };
  std::vector<ScratchOfThisTest*> first, second;
  first.reserve(3), second.reserve(3);
  enter(0, enter, &first);
  const auto again = AllocationsOf([&] { enter(0, enter, &second); });
  EXPECT_EQ(first, second);
  EXPECT_NE(first[0], first[1]);
  EXPECT_NE(first[1], first[2]);
  if (!again) GTEST_SKIP() << "allocations are not counted in this build";
  EXPECT_EQ(*again, 0u) << "each depth's T and its values kept from the first call";
}

// A frozen convolution's Apply allocates its output and nothing else once its thread has applied one as
// large: im2col's rows go into a buffer of the thread's, and a pointwise convolution reads its input.
TEST(Allocations, AFrozenConvolutionAllocatesOnlyItsOutput) {
  for (const model::ConvShape shape : {model::ConvShape{32, 48, 3, 1, 2, 4, 0},  // dilated, causal
                                       model::ConvShape{32, 48, 4, 2, 1, 1, 1},  // strided
                                       model::ConvShape{32, 48, 1, 1, 1, 0}}) {  // pointwise
    model::ParamArena<float> arena;
    Rng rng(7);
    const model::Conv1d<float> conv(&arena, "conv", shape, rng);
    arena.FreezeForInference();
    const model::Mat<float> x = model::Mat<float>::Random(44, 32);
    model::Mat<float> first = conv.Apply(x), second;
    const auto allocations = AllocationsOf([&] { second = conv.Apply(x); });
    if (!allocations) GTEST_SKIP() << "allocations are not counted in this build";
    EXPECT_EQ(*allocations, 1u) << "kernel " << shape.kernel << ", stride " << shape.stride;
    EXPECT_EQ(first, second);
  }
}

// The VQ-VAE's networks, frozen, allocate only their results, and a residual block applied in place or the
// decoder into rows it keeps nothing, once their thread has applied them to an input as long: every
// intermediate is in the thread's buffers (model/scratch.hpp).
TEST(Allocations, TheFrozenVqVaeNetworksAllocateOnlyTheirResults) {
  for (const bool causal : {true, false}) {
    model::VqConfig config;
    config.causal_encoder = causal;
    model::ParamArena<float> arena;
    Rng rng(11);
    const model::VqEncoder<float> encoder(&arena, config, 40, rng);
    const model::VqDecoder<float> decoder(&arena, config, 30, rng);
    const model::ResBlock<float> block(&arena, "block", config.width, 3, rng, causal);
    arena.FreezeForInference();
    const model::Mat<float> frames = model::Mat<float>::Random(44, 40);
    const model::Mat<float> codes = model::Mat<float>::Random(11, config.code_dim);
    model::Mat<float> trunk = model::Mat<float>::Random(22, config.width), encoded, decoded;
    encoded = encoder.Apply(frames);  // the thread's buffers grow to these inputs
    decoded = decoder.Apply(codes);
    block.ApplyInPlace(trunk.data(), 22);
    const auto encoding = AllocationsOf([&] { encoded = encoder.Apply(frames); });
    const auto decoding = AllocationsOf([&] { decoded = decoder.Apply(codes); });
    const auto residual = AllocationsOf([&] { block.ApplyInPlace(trunk.data(), 22); });
    model::KeptRows<float> kept;
    decoder.ApplyInto(codes.data(), 11, &kept);
    const auto decoding_into_kept_rows = AllocationsOf([&] { decoder.ApplyInto(codes.data(), 11, &kept); });
    if (!encoding) GTEST_SKIP() << "allocations are not counted in this build";
    EXPECT_EQ(*encoding, 1u) << "causal " << causal;
    EXPECT_EQ(*decoding, 1u) << "causal " << causal;
    EXPECT_EQ(*residual, 0u) << "causal " << causal;
    EXPECT_EQ(*decoding_into_kept_rows, 0u) << "causal " << causal;
    EXPECT_EQ(kept.Output(), decoded) << "causal " << causal;
    EXPECT_EQ(encoded.rows(), 11);
    EXPECT_EQ(decoded.rows(), 44);
  }
}

// A frozen transformer's decoding step allocates nothing once its thread and its state have taken a step:
// the tokens are in a matrix of the thread's, the stream and logits in the state's, and the key/value caches
// grow within what they hold (the served decoding's steps).
TEST(Allocations, AFrozenDecodingStepAllocatesNothing) {
  model::GeneratorConfig config;
  model::Generator<float> gen(config, 64, 3);
  gen.arena().FreezeForInference();
  const model::Mat<float> objects = model::Mat<float>::Random(3, model::kObjectFeatureDims);
  const model::Mat<float> gaze = model::Mat<float>::Random(1, model::kGazeFeatureDims);
  model::Mat<float> logits;
  model::DecodeState<float> state =
      gen.Begin(objects, {1, 2}, model::Mat<float>::Random(2, model::kGazeFeatureDims), &logits);
  gen.Step(5, gaze, &state);
  gen.Step(6, gaze, &state);
  const auto allocations = AllocationsOf([&] { gen.Step(7, gaze, &state); });
  EXPECT_EQ(state.position, 6);
  EXPECT_EQ(state.logits.cols(), 65);
  if (!allocations) GTEST_SKIP() << "allocations are not counted in this build";
  EXPECT_EQ(*allocations, 0u);
}

// Encoding an input that grows by a code at a time from the trace of the one before, as a device's memory
// does, allocates nothing once the trace, the thread's buffers and the code list have held a longer input:
// the trace's layers keep their rows (KeptRows), the quantizer's products are in buffers of the thread's
// and the codes go into the caller's list.
TEST(Allocations, EncodingAGrowingInputFromItsTraceAllocatesNothing) {
  model::VqConfig config;
  model::VqVae<float> vq(config, model::kPoseFeatureDims, kPoseDims, 7);
  vq.arena().FreezeForInference();
  const model::Mat<float> frames = model::Mat<float>::Random(44, model::kPoseFeatureDims);
  model::EncoderTrace<float> trace;
  std::vector<int> codes;
  vq.EncodeFrom(frames, 0, &trace, &codes);  // the trace, the buffers and the codes grow to 44 frames
  int unchanged = 0;
  for (int n = 8; n <= 44; n += 4) {
    const model::Mat<float> input = frames.topRows(n);
    const auto allocations = AllocationsOf([&] { vq.EncodeFrom(input, unchanged, &trace, &codes); });
    EXPECT_EQ(codes, vq.Encode(input)) << n << " frames";
    unchanged = n;
    if (!allocations) GTEST_SKIP() << "allocations are not counted in this build";
    EXPECT_EQ(*allocations, 0u) << n << " frames";
  }
}

// The goal network, frozen, allocates only its output once its thread has applied it to a batch of the same
// size: its hidden layers are in the thread's matrices, which reallocate when the batch size changes.
TEST(Allocations, TheFrozenGoalNetworkAllocatesOnlyItsOutput) {
  model::GoalNet<float> net(32, 5);
  net.arena().FreezeForInference();
  const model::Mat<float> query = model::Mat<float>::Random(1, model::kGoalFeatureDims);
  model::Mat<float> first = net.Apply(query), second;
  const auto allocations = AllocationsOf([&] { second = net.Apply(query); });
  if (!allocations) GTEST_SKIP() << "allocations are not counted in this build";
  EXPECT_EQ(*allocations, 1u);
  EXPECT_EQ(first, second);
}

// The goal network applied into a matrix of the caller's, the goal query, the observed reach timing and the
// calibration features allocate nothing once their thread has made one as large: the served forecast's
// goal reach, timed reach and calibration.
TEST(Allocations, TheGoalQueryTimingAndCalibrationAllocateNothing) {
  model::GoalNet<float> net(32, 5);
  net.arena().FreezeForInference();
  const Trial trial = synth::GenerateSubject(3, synth::SynthOptions{})[0];
  const PredictorInput input = TrialWindow(trial, DetectedOnset(trial, OnsetConfig{}), 20);
  const std::vector<Frame> held = HeldLastTracked(input.frames);
  const model::CanonicalWindow window = model::MakeCanonicalWindow(input.frames, input.objects);
  std::optional<model::GoalQuery> query;
  std::optional<double> time_left;
  model::Mat<float> net_in(1, model::kGoalFeatureDims), net_out;
  const auto serve_parts = [&] {
    int object = -1;
    query = model::QueryFor(held, input.objects, window, input.frame_rate, &object);
    if (!query) return model::CalibrationInput{};
    net_in = query->features.transpose().cast<float>();
    net.ApplyInto(net_in, &net_out);
    time_left = ObservedTimeLeft(held, input.frame_rate, query->hand, input.objects[object].Centre(), 0.85);
    return model::CalibrationFeatures(0.7, true, true, 20, false);
  };
  serve_parts();  // the thread's buffers grow to this input
  const auto allocations = AllocationsOf(serve_parts);
  ASSERT_TRUE(query.has_value()) << "the window's gaze is on an object";
  EXPECT_TRUE(time_left.has_value()) << "the hand has closed on the object";
  EXPECT_EQ(net_out.rows(), 1);
  if (!allocations) GTEST_SKIP() << "allocations are not counted in this build";
  EXPECT_EQ(*allocations, 0u);
}

// A minimum-jerk reach of both hands allocates only its frames: its goals and paths are held in place. Into
// frames that hold as many already, it allocates nothing.
TEST(Allocations, AMinimumJerkReachAllocatesOnlyItsFrames) {
  std::vector<Frame> held(12);
  for (size_t t = 0; t < held.size(); ++t) {
    held[t].joints.setConstant(0.01 * static_cast<double>(t));
    held[t].tracked[0] = held[t].tracked[1] = true;
  }
  ReachGoals goals;
  goals.Add({Side::kLeft, Eigen::Vector3d(0.3, 0.1, 0.8), 0.6});
  goals.Add({Side::kRight, Eigen::Vector3d(0.5, -0.1, 0.8), 0.9});
  std::vector<Pose> frames, into(70, Pose::Constant(3.0));  // `into` holds another forecast's frames
  // the start velocity that fits a quadratic: its sums are held in place too
  const StartVelocity start = StartVelocity::kFittedAtNewest;
  const auto allocations = AllocationsOf([&] { frames = MinJerkReaches(held, 30.0, goals, 60, start); });
  const auto allocations_into =
      AllocationsOf([&] { MinJerkReachesInto(held, 30.0, goals, 60, start, &into); });
  EXPECT_EQ(frames.size(), 27u);  // the longer reach, 0.9 s at 30 frames/s
  EXPECT_EQ(into, frames);
  if (!allocations) GTEST_SKIP() << "allocations are not counted in this build";
  EXPECT_EQ(*allocations, 1u);
  EXPECT_EQ(*allocations_into, 0u);
}

// A worker's Forecast message, kept from one forecast to the next, allocates nothing once it has held a
// forecast of as many frames: its frames and strings are written over (the server's PublishForecast), and
// every field says what the second forecast says, as a message made field by field does. A new message, as
// the server made one for every forecast until stop 40, allocates its frames and long strings.
TEST(Allocations, AKeptForecastMessageAllocatesNothing) {
  Forecast before;  // every field other than the one after, whose fields are none of them their defaults
  before.frames.assign(40, Pose::Constant(0.25));
  before.end_pose = Pose::Constant(0.5);
  before.target_object_id = 9;
  before.target_probability = 0.25;
  before.time_to_contact = 1.5;
  before.moving_hand = Side::kLeft;
  before.out_of_distribution = false;
  const std::string long_device = "glasses-of-the-ward-3-bed-12-left",
                    long_model = "gazecast-model-1:fedcba9876543210";
  gazecast_msgs::msg::Forecast kept;
  dds::ToForecastMessageInto(
      before, {long_device, 3.25, 1.0 / 60.0, 44, long_model, "convolution", "server-of-the-ward-3-east"},
      &kept);

  Forecast after;
  after.frames.assign(31, Pose::Constant(-0.125));
  after.frames[30][kPoseDims - 1] = 0.75;
  after.end_pose = Pose::Constant(-0.5);
  after.target_object_id = 4;
  after.target_probability = 0.875;
  after.time_to_contact = 0.5;
  after.moving_hand = Side::kRight;
  after.out_of_distribution = true;
  const std::string device = "glasses-of-the-ward-3-bed-12", model = "gazecast-model-2:0123456789abcdef";
  const dds::ForecastLabels labels{device, 12.5, 1.0 / 30.0, 20, model, "linear", "server-of-the-ward-3"};
  const auto again = AllocationsOf([&] { dds::ToForecastMessageInto(after, labels, &kept); });
  gazecast_msgs::msg::Forecast fresh;
  const auto anew = AllocationsOf([&] { dds::ToForecastMessageInto(after, labels, &fresh); });

  gazecast_msgs::msg::Forecast by_hand;
  by_hand.header(dds::MakeHeader(12.5));
  by_hand.device_id(device);
  by_hand.frame_period(1.0 / 30.0);
  by_hand.input_frames(20);
  for (const Pose& p : after.frames) by_hand.frames().push_back(dds::ToHandPose(p));
  by_hand.end_pose(dds::ToHandPose(after.end_pose));
  by_hand.moving_hand(static_cast<uint8_t>(Side::kRight));
  by_hand.target_object_id(4);
  by_hand.target_probability(0.875f);
  by_hand.time_to_contact(0.5);
  by_hand.model_id(model);
  by_hand.variant("linear");
  by_hand.server_id("server-of-the-ward-3");
  by_hand.out_of_distribution(true);
  EXPECT_EQ(kept, by_hand) << "the kept message says what one made field by field says";
  EXPECT_EQ(fresh, by_hand);
  ASSERT_EQ(kept.frames().size(), 31u);
  EXPECT_EQ(dds::FromHandPose(kept.frames()[30]), after.frames[30]);
  EXPECT_EQ(kept.device_id(), device);
  EXPECT_TRUE(kept.out_of_distribution());
  if (!again) GTEST_SKIP() << "allocations are not counted in this build";
  std::cout << *again << " allocations into the kept message, " << *anew << " into a new one\n";
  EXPECT_EQ(*again, 0u);
  EXPECT_GE(*anew, 4u) << "a new message's frames and three long strings";
}

// Two devices with scenes of different sizes, each making its reach again (the same one), fed through their
// sessions into the forecast queue as the server feeds it: each due forecast's input built in a spare job and
// submitted, the workers taking batches on two threads. Calls `each_forecast(allocations, frames)` per due
// forecast of the second reaches.
template <class Each>
void PlayTwoReachesThroughTheQueue(Each&& each_forecast) {
  const server::ServerConfig config;
  Trial trial = synth::GenerateSubject(14, synth::SynthOptions{})[0];
  for (SceneObject& o : trial.objects) o.label += " on the ward's bedside table";  // beyond a short string
  ASSERT_GE(trial.objects.size(), 2u);
  std::vector<std::unique_ptr<server::DeviceSession>> sessions;
  for (const char* id : {"hospital-ward-3/bed-12/glasses", "hospital-ward-3/bed-14/glasses"})
    sessions.push_back(std::make_unique<server::DeviceSession>(id, config));  // beyond a short string
  sessions[0]->SetObjects(trial.objects);
  sessions[1]->SetObjects({trial.objects.begin(), trial.objects.end() - 1});
  std::atomic<size_t> computed{0};
  server::ForecastWorkers workers(2, 16, 4, [&](const std::vector<server::ForecastJob>& batch) {
    for (const server::ForecastJob& job : batch) computed += job.input.frames.empty() ? 0 : 1;
  });
  double t0 = 0;
  for (int reach = 0; reach < 2; ++reach) {
    for (const Frame& source : trial.frames) {
      Frame f = source;
      f.t += t0;
      for (size_t d = 0; d < sessions.size(); ++d) {
        server::DeviceSession& session = *sessions[d];
        f.t += 0.001 * static_cast<double>(d);  // the second device's camera ticks 1 ms later
        session.AddGaze({f.t, f.gaze, f.gaze_valid});
        if (!session.AddHands(f, f.t)) continue;
        const auto submitted = AllocationsOf([&] {
          server::ForecastJob job = workers.Spare(session.Id());
          session.BuildJobInto(&job);
          workers.Submit(std::move(job));
          workers.WaitIdle();  // so that every forecast finds a spare: two jobs in flight never meet
        });
        if (reach == 1) each_forecast(submitted, session.WindowFrames());
      }
    }
    t0 += trial.frames.back().t + 5.0;  // a pause: the reach ends
  }
  EXPECT_GT(computed.load(), 0u);
}

// The server's forecast path up to the predictor: the input built in a job the workers are done with, queued,
// taken in a batch and handed back; long device ids and labels, so short-string storage hides nothing.
TEST(Allocations, TheServersQueueOfForecastsAllocatesNothingOnADevicesNextReach) {
  int forecasts = 0;
  bool counted = true;
  PlayTwoReachesThroughTheQueue([&](std::optional<uint64_t> submitted, int window_frames) {
    if (!submitted) {
      counted = false;
      return;
    }
    ++forecasts;
    EXPECT_EQ(*submitted, 0u) << "the forecast of " << window_frames << " frames";
  });
  if (!counted) GTEST_SKIP() << "allocations are not counted in this build";
  EXPECT_GE(forecasts, 16) << "too few forecasts were due in the second reaches to show anything";
}

// Built anew, a session's forecast input allocates its frames (once, reserved for the reach's window: until
// stop 40 they grew one at a time), its object list and each object's key points (and labels beyond a short
// string): the kept job is what saves them.
TEST(Allocations, ASessionsForecastInputBuiltAnewAllocatesItsFramesAndScene) {
  const server::ServerConfig config;
  const Trial trial = synth::GenerateSubject(14, synth::SynthOptions{})[0];
  ASSERT_FALSE(trial.objects.empty());
  server::DeviceSession session("glasses-01", config);
  session.SetObjects(trial.objects);
  uint64_t expected = 2 + trial.objects.size();
  for (const SceneObject& o : trial.objects) expected += o.label.size() > 15 ? 1 : 0;
  for (const Frame& f : trial.frames) session.AddGaze({f.t, f.gaze, f.gaze_valid});
  size_t due = 0, largest_window = 0;
  for (const Frame& f : trial.frames) {
    if (!session.AddHands(f, 0.0)) continue;
    ++due;
    PredictorInput input;
    const auto built = AllocationsOf([&] { input = session.BuildInput(); });
    if (!built) GTEST_SKIP() << "allocations are not counted in this build";
    largest_window = std::max(largest_window, input.frames.size());
    EXPECT_EQ(*built, expected) << "the input of " << input.frames.size() << " frames";
  }
  EXPECT_GT(due, 0u) << "no forecast was due";
  EXPECT_GE(largest_window, 20u);
}

// Whether a reach's devices are new (their memories too) or made the reach before.
enum class Devices { kNew, kFromTheReachBefore };

// The shipped model's served forecasts along one reach, every 2 frames from 8 to 44, as a device's memory
// sees them: `reach(inputs, memory)` forecasts each input; per forecast, after a first reach has grown the
// thread's buffers.
template <class Reach>
std::optional<double> AllocationsPerServedForecast(const ServedPredictor& served, int devices, Reach&& reach,
                                                   Devices which = Devices::kNew) {
  const Trial trial = synth::GenerateSubject(14, synth::SynthOptions{})[0];
  const int onset = DetectedOnset(trial, served.Model().onset);
  std::vector<PredictorInput> inputs;
  for (int n = 8; n <= 44; n += 2) inputs.push_back(TrialWindow(trial, onset, n));
  std::vector<std::unique_ptr<ForecastMemory>> memories;
  const auto one_reach = [&] {
    if (which == Devices::kNew || memories.empty()) {
      memories.clear();
      for (int d = 0; d < devices; ++d) memories.push_back(served.NewMemory());
    }
    reach(inputs, memories);
  };
  one_reach();
  if (which == Devices::kFromTheReachBefore) one_reach();  // buffers that take turns have seen every size
  const auto allocations = AllocationsOf(one_reach);
  if (!allocations) return std::nullopt;
  return static_cast<double>(*allocations) / static_cast<double>(inputs.size() * devices);
}

const ServedPredictor& Served() {
  static const ServedPredictor served(std::shared_ptr<const model::ForecastModel>(
      model::LoadModelForInference(GAZECAST_SOURCE_DIR "/models/gazecast-default.safetensors")));
  return served;
}

// The devices' forecasts as the server's worker asks for them: in each PredictEach every device's next input
// (a lone device: one request a call), device d `apart`·d inputs ahead of device 0 along the reach (wrapping
// round to its start, a new reach for its memory), the request list kept from call to call, as the worker
// keeps its own. Devices apart start their decodings at different lengths and end them at different steps,
// so the number of open decodings changes within a batch and from one batch to the next.
void AsTheServerApart(size_t apart, const std::vector<PredictorInput>& inputs,
                      const std::vector<std::unique_ptr<ForecastMemory>>& memories) {
  static std::vector<ForecastRequest> requests;
  requests.resize(memories.size());
  for (size_t i = 0; i < inputs.size(); ++i) {
    for (size_t d = 0; d < memories.size(); ++d)
      requests[d] = {&inputs[(i + apart * d) % inputs.size()], memories[d].get()};
    Served().PredictEach(requests, [](size_t, const ForecastResult& result) {
      ASSERT_TRUE(result.error.empty()) << result.error;
    });
  }
}

void AsTheServer(const std::vector<PredictorInput>& inputs,
                 const std::vector<std::unique_ptr<ForecastMemory>>& memories) {
  AsTheServerApart(0, inputs, memories);
}

// BM_ServedReach/1 and /2. 200 allocations per forecast before 2026-12-20, 62 after stop 34, 44 after stop
// 35, 18 after stop 36, 9.9 after stop 37 (the served parts, the canonical window, the encoder's kept
// layers, the learned forecast, the decoding and the decoded frames keep their storage; the goal query,
// timing, calibration, quantizer and decoding steps are off the heap; a device's memory takes what it keeps),
// 8.2 after stop 38 (the object features, the codes, the decoding's start). Through PredictEach, as the
// server's worker calls it for a lone device, it was 65.6 until the batched decoding step had buffers of the
// thread's; since stop 38, 7.2: it also blends into a result of the thread's. Since stop 39 6.1 and 5.0: the
// feature rows and the token fusion's buffers keep their storage, and the input codes are reserved. What is
// left is a new device's memory growing its kept rows (none on its next reach, below). A bound a few above
// today's, not the aim (none); the tests above pin the parts'.
TEST(Allocations, AServedForecastWithTheDevicesMemoryAllocatesFewerThan8Blocks) {
  const auto alone = AllocationsPerServedForecast(Served(), 1, [](const auto& inputs, const auto& memories) {
    for (const PredictorInput& input : inputs) Served().PredictReusing(input, memories[0].get());
  });
  if (!alone) GTEST_SKIP() << "allocations are not counted in this build";
  const auto as_the_server = AllocationsPerServedForecast(Served(), 1, AsTheServer);
  std::cout << *alone << " allocations per forecast, " << *as_the_server << " through PredictEach\n";
  EXPECT_LT(*alone, 8.0);
  EXPECT_LT(*as_the_server, 8.0);
}

// Two devices a PredictEach: 20.5 per forecast after stop 37, 10.8 since RunEach and RunNetworksEach keep
// their lists, results and decodings for the thread's next call, callbacks are passed by reference
// (FunctionRef) and a thread keeps the windows of a batch's first 2 requests, as many as a lone device's
// then; 7.6 since the features, codes, a decoding's start and the blend go into kept storage (stop 38); 5.0
// since the feature rows and the token fusion's buffers keep theirs and the input codes are reserved
// (stop 39).
TEST(Allocations, BatchedServedForecastsAllocateFewerThan8BlocksEach) {
  const auto batched = AllocationsPerServedForecast(Served(), 2, AsTheServer);
  if (!batched) GTEST_SKIP() << "allocations are not counted in this build";
  std::cout << *batched << " allocations per forecast\n";
  EXPECT_LT(*batched, 8.0);
}

// A server's device makes reach after reach with one memory, whose kept rows have grown in the first two
// (storage that takes turns between the memory and the thread, such as the forecast's frames, sees its
// largest size in the second): its next reach, through the server's path, allocates nothing, alone, two
// devices in step, or two at different points of their reaches. Until stop 39 a forecast allocated 2.3
// blocks alone and 2.7 two at once: the pose and gaze feature matrices, 1 each, which Eigen reallocated as
// the input grew by a code every other forecast (now kept rows, read through views), and the token fusion's
// buffers, reallocated as calls alternated between one row and several. Until stop 40 two devices at
// different points allocated 1.4: the buffers sized to a batch's decodings were reallocated whenever one
// ended (now KeptRows, which grow only).
TEST(Allocations, ADevicesNextReachAllocatesNothing) {
  const auto lone = AllocationsPerServedForecast(Served(), 1, AsTheServer, Devices::kFromTheReachBefore);
  if (!lone) GTEST_SKIP() << "allocations are not counted in this build";
  const auto two = AllocationsPerServedForecast(Served(), 2, AsTheServer, Devices::kFromTheReachBefore);
  const auto apart = AllocationsPerServedForecast(
      Served(), 2, [](const auto& inputs, const auto& memories) { AsTheServerApart(6, inputs, memories); },
      Devices::kFromTheReachBefore);  // 12 frames apart
  std::cout << *lone << " allocations per forecast, " << *two << " two devices at once, " << *apart
            << " two at different points\n";
  EXPECT_EQ(*lone, 0.0);
  EXPECT_EQ(*two, 0.0);
  EXPECT_EQ(*apart, 0.0);
}

}  // namespace
