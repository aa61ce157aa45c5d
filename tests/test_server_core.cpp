// The server's logic without a bus: config validation, sample checks, reach segmentation, gaze alignment.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <set>

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <thread>

#include "device_session.hpp"
#include "forecast_workers.hpp"
#include "gazecast/core/kinematics.hpp"
#include "gazecast/core/printable.hpp"
#include "gazecast/data/synth/generator.hpp"
#include "gazecast/dds/convert.hpp"
#include "peer_directory.hpp"
#include "sample_checks.hpp"
#include "server_config.hpp"

namespace gazecast::server {
namespace {

void ExpectConfigError(const std::string& json, const std::string& expected) {
  try {
    ParseServerConfig(json, "server.json");
    FAIL() << "accepted " << json;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

TEST(ServerConfig, DefaultsAndOverrides) {
  const ServerConfig c = ParseServerConfig(R"({"min_input_frames": 12, "devices": ["a", "b"]})", "x");
  EXPECT_EQ(c.min_input_frames, 12);
  EXPECT_EQ(c.devices.size(), 2u);
  EXPECT_EQ(c.model, "default");
  EXPECT_EQ(c.onset.frame_rate, 30.0);  // the defaults' counts are 30 Hz ones, whatever the stream's rate
  const ServerConfig fixed = ParseServerConfig(R"({"noise_speed": 0, "noise_frames": 30})", "x");
  EXPECT_EQ(fixed.onset.noise_speed, 0.0);
  EXPECT_EQ(fixed.onset.noise_frames, 30);
}

TEST(ServerConfig, FrameCountsGivenAreTheStreamsAndThoseLeftOutCoverTheDefaultsTime) {
  const ServerConfig c =
      ParseServerConfig(R"({"frame_rate": 60, "rest_frames": 10, "forecast_every_frames": 3})", "x");
  const OnsetConfig defaults;
  EXPECT_EQ(c.onset.frame_rate, 60.0);
  EXPECT_EQ(c.onset.rest_frames, 10);
  EXPECT_EQ(c.forecast_every_frames, 3);
  EXPECT_EQ(c.onset.onset_frames, 2 * defaults.onset_frames);
  EXPECT_EQ(c.onset.max_frames, 2 * defaults.max_frames);
  EXPECT_EQ(c.onset.speed_smoothing, 2 * defaults.speed_smoothing);
  EXPECT_EQ(c.onset.lookback_frames, 2 * defaults.lookback_frames);
  EXPECT_EQ(c.onset.noise_frames, 2 * defaults.noise_frames);
  EXPECT_EQ(c.min_input_frames, 2 * ServerConfig{}.min_input_frames);
  EXPECT_EQ(c.onset.onset_speed, defaults.onset_speed);
  EXPECT_EQ(AtFrameRate(c.onset, c.frame_rate), c.onset);  // what a session's tracker takes
  const ServerConfig at30 = ParseServerConfig(R"({"frame_rate": 29.97})", "x");  // within 1 %: as 30 Hz
  EXPECT_EQ(at30.onset, defaults);
  EXPECT_EQ(at30.min_input_frames, ServerConfig{}.min_input_frames);
}

TEST(ServerConfig, BadValuesNameTheKeyAndWhatIsAllowed) {
  ExpectConfigError(R"({"min_input_frames": "eight"})", "\"min_input_frames\" must be an integer in 2..1000");
  ExpectConfigError(R"({"frame_rate": -30})", "\"frame_rate\" must be a number in (0, 1000]");
  ExpectConfigError(R"({"domain_id": 400})", "\"domain_id\" must be an integer in 0..232");
  ExpectConfigError(R"({"frame_rat": 30})", "unknown key \"frame_rat\"");
  ExpectConfigError(R"({"rest_speed": 0.5, "onset_speed": 0.2})",
                    "\"rest_speed\" must be below \"onset_speed\"");
  ExpectConfigError(R"({"noise_speed": -0.1})", "\"noise_speed\" must be a number in [0, 10]");
  ExpectConfigError(R"({"devices": [1]})", "\"devices\" must be a list of non-empty device id strings");
  ExpectConfigError("{", "not valid JSON");
  // Found by fuzz_server_config: a number too large for a double escaped as nlohmann's out_of_range.
  ExpectConfigError(R"({"frame_rate": 777777E677})", "not valid JSON");
}

gazecast_msgs::msg::Hands GoodHands() {
  Frame f;
  f.tracked[0] = f.tracked[1] = true;
  f.joints.setConstant(0.1);
  return dds::ToHandsMessage(f, "glasses-01", 0, 100.0);
}

TEST(SampleChecks, RejectBadHands) {
  const ServerConfig config;
  EXPECT_FALSE(CheckHands(GoodHands(), config));
  auto nan = GoodHands();
  nan.right()[7] = NAN;
  EXPECT_EQ(CheckHands(nan, config)->detail, "non-finite right[7]");
  EXPECT_EQ(CheckHands(nan, config)->reason, Reason::kNonFinite);
  nan.right_tracked(false);  // an untracked hand's numbers carry nothing
  EXPECT_FALSE(CheckHands(nan, config));
  auto far = GoodHands();
  far.left()[0] = 12.0;
  EXPECT_EQ(CheckHands(far, config)->reason, Reason::kOutsideWorkspace);
  EXPECT_NE(CheckHands(far, config)->detail.find("outside the workspace"), std::string::npos);
  auto frame = GoodHands();
  frame.header().frame_id("camera");
  EXPECT_EQ(CheckHands(frame, config)->reason, Reason::kUnknownFrameId);
  EXPECT_NE(CheckHands(frame, config)->detail.find("unknown frame_id 'camera'"), std::string::npos);
  auto nobody = GoodHands();
  nobody.device_id("");
  EXPECT_EQ(CheckHands(nobody, config)->reason, Reason::kEmptyDeviceId);
  ServerConfig allow;
  allow.devices = {"glasses-02"};
  EXPECT_EQ(CheckHands(GoodHands(), allow)->reason, Reason::kUnknownDevice);
  EXPECT_NE(CheckHands(GoodHands(), allow)->detail.find("unknown device 'glasses-01'"), std::string::npos);
  auto confidence = GoodHands();
  confidence.left_confidence(1.5f);
  EXPECT_EQ(CheckHands(confidence, config)->reason, Reason::kBadConfidence);
}

TEST(SampleChecks, LongIdsAndLabelsAreRejectedAndNeverPrintedWhole) {
  const ServerConfig config;
  auto hostile = GoodHands();
  hostile.device_id(std::string(100000, 'x'));
  ASSERT_TRUE(CheckHands(hostile, config));
  EXPECT_EQ(CheckHands(hostile, config)->reason, Reason::kIdTooLong);
  EXPECT_LT(CheckHands(hostile, config)->detail.size(), 100u);
  auto at_limit = GoodHands();
  at_limit.device_id(std::string(kMaxIdBytes, 'x'));
  EXPECT_FALSE(CheckHands(at_limit, config));
  auto frame = GoodHands();
  frame.header().frame_id(std::string(kMaxIdBytes + 1, 'w'));
  EXPECT_EQ(CheckHands(frame, config)->reason, Reason::kIdTooLong);
  SceneObject pen{1, std::string(200, 'p'), {{0, 0.3, 0}}};
  EXPECT_EQ(CheckObjects(dds::ToObjectsMessage({pen}, "glasses-01", 1.0), config)->reason,
            Reason::kIdTooLong);

  auto newline = GoodHands();
  newline.header().frame_id("cam\nera\x1b[2J");
  const std::string detail = CheckHands(newline, config)->detail;
  EXPECT_NE(detail.find("cam\\x0aera\\x1b[2J"), std::string::npos) << detail;
  EXPECT_EQ(detail.find('\n'), std::string::npos);
  EXPECT_EQ(Printable(std::string(100000, 'a')), std::string(kMaxIdBytes, 'a') + "...(100000 bytes)");
  EXPECT_EQ(Printable("glasses-01"), "glasses-01");
  EXPECT_EQ(Printable("a\\b\xff"), "a\\x5cb\\xff");
}

TEST(SampleChecks, EveryReasonHasItsOwnStableName) {
  std::set<std::string> names;
  for (int r = 0; r < kReasonCount; ++r) {
    const std::string name = Name(static_cast<Reason>(r));
    EXPECT_TRUE(std::regex_match(name, std::regex("[a-z_]+"))) << name;
    EXPECT_NE(name, "unknown");
    names.insert(name);
  }
  EXPECT_EQ(names.size(), static_cast<size_t>(kReasonCount));
}

TEST(SampleChecks, RejectBadObjects) {
  const ServerConfig config;
  SceneObject pen{1, "pen", {{0, 0.3, 0}, {0.1, 0.3, 0}}};
  auto m = dds::ToObjectsMessage({pen}, "glasses-01", 1.0);
  EXPECT_FALSE(CheckObjects(m, config));
  m.objects()[0].keypoint_count(5);
  EXPECT_EQ(CheckObjects(m, config)->reason, Reason::kBadKeypointCount);
  EXPECT_NE(CheckObjects(m, config)->detail.find("keypoint_count 5 outside 1..4"), std::string::npos);
  m.objects()[0].keypoint_count(0);
  EXPECT_EQ(CheckObjects(m, config)->reason, Reason::kBadKeypointCount);
  auto twice = dds::ToObjectsMessage({pen, pen}, "glasses-01", 1.0);
  EXPECT_EQ(CheckObjects(twice, config)->reason, Reason::kDuplicateObjectId);
  EXPECT_NE(CheckObjects(twice, config)->detail.find("duplicate object id 1"), std::string::npos);
}

Trial QuietTrial(const std::string& motion) {
  synth::SynthOptions options;
  synth::Subject subject = synth::MakeSubject(0, options.seed);
  subject.joint_jitter = subject.hand_jitter = 0.0;
  return synth::GenerateTrial(subject, 0, motion, 0, options);
}

TEST(DeviceSession, FindsTheReachInALiveStreamAndEndsItAfterContact) {
  const ServerConfig config;
  Trial trial = QuietTrial("pick_bottle");
  for (int k = 1; k <= 12; ++k) {  // the hand stays where it grasped
    Frame still = trial.frames.back();
    still.t += 1.0 / trial.frame_rate;
    trial.frames.push_back(still);
  }
  DeviceSession session("glasses-01", config);
  int first_forecast = -1, onset_window = -1;
  for (size_t i = 0; i < trial.frames.size(); ++i) {
    ASSERT_EQ(session.CheckHandsStamp(trial.frames[i].t), StampCheck::kAccept);
    if (session.AddHands(trial.frames[i], 0.0) && first_forecast < 0) {
      first_forecast = static_cast<int>(i);
      onset_window = static_cast<int>(i) + 1 - session.WindowFrames();
    }
  }
  ASSERT_GE(first_forecast, 0) << "the reach was never found";
  EXPECT_EQ(first_forecast - onset_window + 1, config.min_input_frames);
  // The live onset agrees with the offline one the data set statistics use.
  const auto speeds = Speeds(SmoothedTrack(trial, Side::kRight, joint::kWrist), trial.frame_rate);
  const int offline = MotionOnsetFrame(speeds, ArgMax(speeds, 0, trial.contact_frame + 1));
  EXPECT_NEAR(onset_window, offline, 4);
  EXPECT_FALSE(session.Reaching()) << "the reach ends once the hand holds still after contact";
}

TEST(DeviceSession, TimeGoingBackwardsIsRejectedAndAJumpRestarts) {
  const ServerConfig config;
  DeviceSession session("d", config);
  EXPECT_EQ(session.CheckHandsStamp(10.0), StampCheck::kAccept);
  EXPECT_EQ(session.CheckHandsStamp(9.0), StampCheck::kBackwards);
  EXPECT_EQ(session.CheckHandsStamp(10.0), StampCheck::kBackwards);
  EXPECT_EQ(session.CheckHandsStamp(10.03), StampCheck::kAccept);
  EXPECT_EQ(session.CheckHandsStamp(100.0), StampCheck::kJumpRestart);
  EXPECT_EQ(session.clock_jumps, 1u);
  // A clock that was set back for good is believed after enough samples.
  int rejected = 0;
  for (int i = 0; i < 40 && session.CheckHandsStamp(1.0 + i * 0.03) == StampCheck::kBackwards; ++i)
    ++rejected;
  EXPECT_EQ(rejected, 29);
}

TEST(DeviceSession, AlignsGazeToHandFrameTimes) {
  const ServerConfig config;
  const Trial trial = QuietTrial("pick_pen");
  DeviceSession session("d", config);
  // Gaze arrives at its own times, half a frame off the hand frames.
  for (const auto& f : trial.frames)
    session.AddGaze({f.t + 0.5 / 30.0, Eigen::Vector3d(f.t + 0.5 / 30.0, 0.0, 0.0), true});  // x = time
  PredictorInput input;
  for (const auto& f : trial.frames)
    if (session.AddHands(f, 0.0)) {
      input = session.BuildInput();
      break;
    }
  ASSERT_FALSE(input.frames.empty());
  for (const auto& f : input.frames) {
    if (f.t < trial.frames.front().t + 1.0 / 30.0) continue;
    EXPECT_TRUE(f.gaze_valid);
    EXPECT_NEAR(f.gaze.x(), f.t, 1e-9) << "interpolated between the samples around the frame";
  }
}

TEST(DeviceSession, APauseInTheStreamEndsTheReach) {
  const ServerConfig config;
  const Trial trial = QuietTrial("pick_bottle");
  DeviceSession session("d", config);
  size_t i = 0;
  while (i < trial.frames.size() && !session.Reaching()) session.AddHands(trial.frames[i++], 0.0);
  ASSERT_TRUE(session.Reaching());
  Frame later = trial.frames[i];
  later.t += 1.0;
  session.AddHands(later, 0.0);
  EXPECT_FALSE(session.Reaching());
}

}  // namespace
}  // namespace gazecast::server

namespace gazecast::server {
namespace {

// A compute that blocks until released, so that the test decides what is waiting when.
class Gate {
 public:
  void Enter(const ForecastJob& job) {
    std::unique_lock<std::mutex> lock(mutex_);
    entered_.push_back(job.device + "@" + std::to_string(job.newest_stamp));
    changed_.notify_all();
    changed_.wait(lock, [this] { return open_; });
  }
  void WaitEntered(size_t n) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return entered_.size() >= n; });
  }
  void Open() {
    std::lock_guard<std::mutex> lock(mutex_);
    open_ = true;
    changed_.notify_all();
  }
  std::vector<std::string> Entered() {
    std::lock_guard<std::mutex> lock(mutex_);
    return entered_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  bool open_ = false;
  std::vector<std::string> entered_;
};

// A compute that runs `each` on every job of a batch, in order.
ForecastWorkers::Compute EachJob(std::function<void(const ForecastJob&)> each) {
  return [each = std::move(each)](const std::vector<ForecastJob>& batch) {
    for (const ForecastJob& job : batch) each(job);
  };
}

ForecastJob Job(const std::string& device, double stamp) {
  ForecastJob j;
  j.device = device, j.newest_stamp = stamp;
  return j;
}

TEST(ForecastWorkers, ANewerInputSupersedesTheWaitingForecastOfItsDevice) {
  Gate gate;
  ForecastWorkers workers(1, 16, 16, EachJob([&](const ForecastJob& j) { gate.Enter(j); }));
  EXPECT_EQ(workers.Submit(Job("a", 1)), ForecastWorkers::Outcome::kQueued);
  gate.WaitEntered(1);  // "a"@1 is being computed
  EXPECT_EQ(workers.Submit(Job("a", 2)), ForecastWorkers::Outcome::kQueued);
  EXPECT_EQ(workers.Submit(Job("b", 2)), ForecastWorkers::Outcome::kQueued);
  EXPECT_EQ(workers.Submit(Job("a", 3)), ForecastWorkers::Outcome::kSupersededOne);
  EXPECT_EQ(workers.Waiting(), 2u);
  gate.Open();
  workers.WaitIdle();
  EXPECT_EQ(gate.Entered(), (std::vector<std::string>{"a@1.000000", "a@3.000000", "b@2.000000"}));
}

TEST(ForecastWorkers, ABacklogIsComputedInBatchesOfAtMostTheLimitOldestFirst) {
  Gate gate;
  std::vector<std::vector<std::string>> batches;
  ForecastWorkers workers(1, 16, 3, [&](const std::vector<ForecastJob>& batch) {
    std::vector<std::string> devices;
    for (const ForecastJob& j : batch) devices.push_back(j.device);
    batches.push_back(devices);
    gate.Enter(batch.front());
  });
  workers.Submit(Job("a", 1));
  gate.WaitEntered(1);  // alone: nothing else was waiting
  for (const char* device : {"b", "c", "d", "e", "f"}) workers.Submit(Job(device, 1));
  workers.Submit(Job("a", 2));  // a's device is being computed: it waits for the next batch
  gate.Open();
  workers.WaitIdle();
  EXPECT_EQ(batches, (std::vector<std::vector<std::string>>{{"a"}, {"b", "c", "d"}, {"e", "f", "a"}}));
}

TEST(ForecastWorkers, AFullQueueDropsItsOldestWaitingForecast) {
  Gate gate;
  ForecastWorkers workers(1, 2, 16, EachJob([&](const ForecastJob& j) { gate.Enter(j); }));
  workers.Submit(Job("a", 1));
  gate.WaitEntered(1);
  workers.Submit(Job("b", 1));
  workers.Submit(Job("c", 1));
  std::string dropped;
  EXPECT_EQ(workers.Submit(Job("d", 1), &dropped), ForecastWorkers::Outcome::kDroppedOldest);
  EXPECT_EQ(dropped, "b");
  gate.Open();
  workers.WaitIdle();
  EXPECT_EQ(gate.Entered().size(), 3u);  // a, c, d
}

struct MemoryOfTheTest : ForecastMemory {};

// Computed, superseded or dropped, a job comes back as a spare with its storage and without its device's
// counters and memory, for that device only; a device with none gets a new job.
TEST(ForecastWorkers, ASpareIsAJobTheWorkersAreDoneWithItsStorageKeptItsDevicesStateNot) {
  Gate gate;
  ForecastWorkers workers(1, 1, 16, EachJob([&](const ForecastJob& j) { gate.Enter(j); }));
  std::map<std::string, const Frame*> storage;
  const auto submit = [&](const std::string& device, double stamp) {
    ForecastJob job = Job(device, stamp);
    job.input.frames.resize(30);
    job.counters = std::make_shared<ForecastCounters>();
    job.memory = std::make_shared<MemoryOfTheTest>();
    storage[device + "@" + std::to_string(static_cast<int>(stamp))] = job.input.frames.data();
    return workers.Submit(std::move(job));
  };
  submit("a", 1);
  gate.WaitEntered(1);
  submit("b", 1);
  EXPECT_EQ(submit("b", 2), ForecastWorkers::Outcome::kSupersededOne);
  EXPECT_EQ(workers.Spare("x").input.frames.capacity(), 0u);  // b's job is b's
  const ForecastJob superseded = workers.Spare("b");
  EXPECT_EQ(superseded.input.frames.data(), storage.at("b@1"));
  EXPECT_EQ(superseded.counters, nullptr);
  EXPECT_EQ(superseded.memory, nullptr);
  EXPECT_EQ(submit("c", 1), ForecastWorkers::Outcome::kDroppedOldest);  // b@2: the queue holds one
  const ForecastJob dropped = workers.Spare("b");
  EXPECT_EQ(dropped.input.frames.data(), storage.at("b@2"));
  EXPECT_EQ(dropped.memory, nullptr);
  gate.Open();
  workers.WaitIdle();  // a@1, then c@1
  for (const std::string device : {"a", "c"}) {
    const ForecastJob computed = workers.Spare(device);
    EXPECT_EQ(computed.input.frames.data(), storage.at(device + "@1"));
    EXPECT_EQ(computed.counters, nullptr);
    EXPECT_EQ(computed.memory, nullptr);
  }
  EXPECT_EQ(workers.Spare("a").input.frames.capacity(), 0u);
}

// An input built over another device's (more frames, more objects, another rate) is the one built anew.
TEST(DeviceSession, AnInputBuiltOverAnothersIsTheOneBuiltAnew) {
  ServerConfig config;
  const auto trials = synth::GenerateSubject(3, synth::SynthOptions{});
  DeviceSession long_reach("a", config), short_reach("b", config);
  std::vector<SceneObject> fewer = trials[1].objects;
  ASSERT_GE(fewer.size(), 2u);
  fewer.pop_back();
  fewer.front().label = "x";
  long_reach.SetObjects(trials[0].objects);
  short_reach.SetObjects(fewer);
  PredictorInput reused;
  for (const Frame& f : trials[0].frames) {
    long_reach.AddGaze({f.t, f.gaze, f.gaze_valid});
    if (long_reach.AddHands(f, 0.0)) long_reach.BuildInputInto(&reused);
  }
  ASSERT_GT(reused.frames.size(), 20u);
  reused.frame_rate = 60.0;
  int compared = 0;
  for (const Frame& f : trials[1].frames) {
    short_reach.AddGaze({f.t, f.gaze, f.gaze_valid});
    if (!short_reach.AddHands(f, 0.0) || compared > 0) continue;
    short_reach.BuildInputInto(&reused);
    const PredictorInput anew = short_reach.BuildInput();
    EXPECT_EQ(reused.frame_rate, anew.frame_rate);
    ASSERT_EQ(reused.frames.size(), anew.frames.size());
    for (size_t i = 0; i < anew.frames.size(); ++i) {
      EXPECT_EQ(reused.frames[i].t, anew.frames[i].t);
      EXPECT_EQ(reused.frames[i].joints, anew.frames[i].joints);
      EXPECT_EQ(reused.frames[i].gaze, anew.frames[i].gaze);
      EXPECT_EQ(reused.frames[i].gaze_valid, anew.frames[i].gaze_valid);
      EXPECT_EQ(reused.frames[i].tracked[0], anew.frames[i].tracked[0]);
      EXPECT_EQ(reused.frames[i].tracked[1], anew.frames[i].tracked[1]);
    }
    ASSERT_EQ(reused.objects.size(), fewer.size());
    for (size_t i = 0; i < fewer.size(); ++i) {
      EXPECT_EQ(reused.objects[i].id, fewer[i].id);
      EXPECT_EQ(reused.objects[i].label, fewer[i].label);
      EXPECT_EQ(reused.objects[i].keypoints, fewer[i].keypoints);
    }
    ++compared;
  }
  EXPECT_EQ(compared, 1);
}

TEST(ForecastWorkers, EveryCoreWorksAndEachDeviceStaysInOrder) {
  std::mutex mutex;
  std::condition_variable second_thread;
  std::map<std::string, std::vector<double>> seen;
  std::set<std::thread::id> threads;
  bool gave_up = false;
  {
    const auto record = [&](const ForecastJob& j) {
      std::unique_lock<std::mutex> lock(mutex);
      seen[j.device].push_back(j.newest_stamp);
      threads.insert(std::this_thread::get_id());
      second_thread.notify_all();
      // The jobs are too short for a second worker to wake before one worker drains them all; so each job
      // waits until another worker has started one too (once; a pool that never does fails below).
      if (!gave_up &&
          !second_thread.wait_for(lock, std::chrono::seconds(10), [&] { return threads.size() > 1; }))
        gave_up = true;
    };
    ForecastWorkers workers(4, 1000, 16, EachJob(record));
    for (int k = 0; k < 50; ++k)
      for (int d = 0; d < 40; ++d) workers.Submit(Job("d" + std::to_string(d), k));
    workers.WaitIdle();
  }
  EXPECT_GT(threads.size(), 1u);
  for (const auto& [device, stamps] : seen)
    EXPECT_TRUE(std::is_sorted(stamps.begin(), stamps.end())) << device;
}

TEST(ForecastWorkers, AnIdleWorkerTakesOtherDevicesWhileOneDeviceIsBeingComputed) {
  Gate gate;
  std::mutex mutex;
  std::vector<std::string> done;
  ForecastWorkers workers(2, 16, 16, EachJob([&](const ForecastJob& j) {
                            if (j.device == "slow") gate.Enter(j);
                            std::lock_guard<std::mutex> lock(mutex);
                            done.push_back(j.device + "@" + std::to_string(static_cast<int>(j.newest_stamp)));
                          }));
  workers.Submit(Job("slow", 1));
  gate.WaitEntered(1);
  workers.Submit(Job("slow", 2));  // must wait for slow@1: one forecast of a device at a time
  for (int d = 0; d < 6; ++d) workers.Submit(Job("d" + std::to_string(d), 1));
  auto finished = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return done.size();
  };
  for (int spin = 0; spin < 10000 && finished() < 6; ++spin)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(finished(), 6u) << "the second worker computes every other device meanwhile";
  EXPECT_EQ(workers.Waiting(), 1u);
  gate.Open();
  workers.WaitIdle();
  EXPECT_EQ(gate.Entered(), (std::vector<std::string>{"slow@1.000000", "slow@2.000000"}));
  EXPECT_EQ(done.back(), "slow@2");
}

TEST(PeerDirectory, EachDeviceHasOneLiveOwnerAndAServerThatGoesHandsItsDevicesOver) {
  PeerDirectory a("server-a", 1.0, 0.5, 0.0), b("server-b", 1.0, 0.5, 0.0);
  EXPECT_FALSE(a.Owns("glasses-01", 0.2)) << "no forecasts before the peers are heard";
  for (double t = 0.0; t <= 2.0; t += 0.25)
    for (PeerDirectory* p : {&a, &b}) p->Heard("server-a", t), p->Heard("server-b", t);
  int owned_by_a = 0;
  for (int d = 0; d < 64; ++d) {
    const std::string device = "glasses-" + std::to_string(d);
    EXPECT_NE(a.Owns(device, 2.0), b.Owns(device, 2.0)) << device;
    owned_by_a += a.Owns(device, 2.0);
  }
  EXPECT_GT(owned_by_a, 16);
  EXPECT_LT(owned_by_a, 48);
  b.Heard("server-b", 3.0);  // server-a went silent at 2.0
  EXPECT_EQ(b.Live(3.2), (std::vector<std::string>{"server-b"}));
  for (int d = 0; d < 64; ++d) EXPECT_TRUE(b.Owns("glasses-" + std::to_string(d), 3.2));
  EXPECT_EQ(RendezvousScore("server-a", "glasses-01"), RendezvousScore("server-a", "glasses-01"));
  EXPECT_NE(RendezvousScore("server-a", "glasses-01"), RendezvousScore("server-b", "glasses-01"));
}

}  // namespace
}  // namespace gazecast::server
