// Interop with a second DDS vendor: the Fast DDS gazecast-server's forecasts reach an Eclipse Cyclone DDS C
// subscriber (client/cyclone/forecast_listener.c), and hand frames from a Cyclone DDS C publisher reach a
// Fast DDS reader. Real processes on a real bus, on loopback, on a DDS domain of this test run's own.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "gazecast/data/synth/generator.hpp"
#include "gazecast/data/synth/subject.hpp"
#include "gazecast/dds/convert.hpp"
#include "gazecast/dds/endpoints.hpp"
#include "gazecast/dds/topics.hpp"
#include "gazecast_msgs/msg/ForecastPubSubTypes.h"
#include "gazecast_msgs/msg/GazePubSubTypes.h"
#include "gazecast_msgs/msg/HandsPubSubTypes.h"
#include "gazecast_msgs/msg/ObjectsPubSubTypes.h"
#include "gazecast_msgs/msg/StatusPubSubTypes.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using gazecast::testing::ChildProcess;

const std::string kBinDir = GAZECAST_BIN_DIR;
const std::string kCycloneConfig = std::string(GAZECAST_CONFIG_DIR) + "/cyclonedds_loopback.xml";

constexpr unsigned kTestTimeLimitSeconds = 55;

template <class Condition>
bool WaitUntil(Condition condition, double seconds) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  while (!condition()) {
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

// One "forecast key=value ..." line of the Cyclone listener.
using ForecastLine = std::map<std::string, std::string>;

std::vector<ForecastLine> ParseForecastLines(const std::string& output) {
  std::vector<ForecastLine> lines;
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("forecast ", 0) != 0) continue;
    ForecastLine fields;
    std::istringstream words(line.substr(9));
    std::string word;
    while (words >> word) {
      const auto equals = word.find('=');
      if (equals != std::string::npos) fields[word.substr(0, equals)] = word.substr(equals + 1);
    }
    lines.push_back(fields);
  }
  return lines;
}

std::string StampText(const builtin_interfaces::msg::Time& stamp) {
  char text[32];
  std::snprintf(text, sizeof(text), "%d.%09u", stamp.sec(), stamp.nanosec());
  return text;
}

class CycloneInteropTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // A hard bound whatever hangs: SIGALRM ends this process, and PR_SET_PDEATHSIG its children with it.
    ::alarm(kTestTimeLimitSeconds);
    domain_ = gazecast::testing::UniqueDomain(5);
    dir_ = fs::temp_directory_path() / ("gazecast_interop_cyclone_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    dds_options_.domain_id = domain_;
  }
  void TearDown() override {
    ::alarm(0);
    if (!HasFailure()) fs::remove_all(dir_);  // kept on failure: the programs' output explains it
  }

  int domain_ = 0;
  fs::path dir_;
  gazecast::dds::DdsOptions dds_options_;
};

// Publishes a synthetic reach as a sensor would (objects once, then gaze and hands at 30 Hz, real time).
void PlayReach(gazecast::dds::DdsParticipant& participant, const std::string& device) {
  gazecast::synth::SynthOptions synth_options;
  const gazecast::Trial trial = gazecast::synth::GenerateTrial(
      gazecast::synth::MakeSubject(0, synth_options.seed), 0, "pick_bottle", 0, synth_options);
  ASSERT_GT(trial.frames.size(), 30u);

  gazecast::dds::TopicWriter<gazecast_msgs::msg::HandsPubSubType> hands(participant, gazecast::topic::kHands,
                                                                        "hands_writer");
  gazecast::dds::TopicWriter<gazecast_msgs::msg::GazePubSubType> gaze(participant, gazecast::topic::kGaze,
                                                                      "gaze_writer");
  gazecast::dds::TopicWriter<gazecast_msgs::msg::ObjectsPubSubType> objects(
      participant, gazecast::topic::kObjects, "objects_writer");
  ASSERT_TRUE(WaitUntil(
      [&] { return hands.MatchedReaders() > 0 && gaze.MatchedReaders() > 0 && objects.MatchedReaders() > 0; },
      10.0))
      << "the server's readers did not match within 10 s";

  const double stamp_base = gazecast::dds::WallClockSeconds();
  ASSERT_TRUE(objects.Write(gazecast::dds::ToObjectsMessage(trial.objects, device, stamp_base)));
  const auto start = Clock::now();
  uint32_t frame_index = 0;
  for (const gazecast::Frame& frame : trial.frames) {
    std::this_thread::sleep_until(
        start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(frame.t)));
    ASSERT_TRUE(gaze.Write(gazecast::dds::ToGazeMessage(frame, device, stamp_base + frame.t)));
    ASSERT_TRUE(
        hands.Write(gazecast::dds::ToHandsMessage(frame, device, frame_index++, stamp_base + frame.t)));
  }
  hands.WaitForAcknowledgments(5.0);
  gaze.WaitForAcknowledgments(5.0);
  objects.WaitForAcknowledgments(5.0);
}

TEST_F(CycloneInteropTest, CycloneListenerReceivesTheServersForecasts) {
  const std::string device = "interop-cyclone";
  constexpr int kWantedForecasts = 5;

  ChildProcess server(
      {kBinDir + "/gazecast-server", "--domain", std::to_string(domain_), "--model", "constant-velocity"},
      dir_ / "server.log");
  ASSERT_TRUE(server.Started());
  ChildProcess listener(
      {kBinDir + "/gazecast-cyclone-listener", "--domain", std::to_string(domain_), "--count",
       std::to_string(kWantedForecasts), "--device", device, "--timeout", "30", "--config", kCycloneConfig},
      dir_ / "listener.log");
  ASSERT_TRUE(listener.Started());

  // What the Fast DDS side itself receives, to compare the Cyclone side's decoding against.
  std::mutex fastdds_mutex;
  std::map<std::string, gazecast_msgs::msg::Forecast> fastdds_forecasts;  // by stamp text
  gazecast::dds::DdsParticipant participant(dds_options_);
  gazecast::dds::TopicReader<gazecast_msgs::msg::ForecastPubSubType> forecast_reader(
      participant, gazecast::topic::kForecast, "forecast_reader",
      [&](const gazecast_msgs::msg::Forecast& forecast, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(fastdds_mutex);
        fastdds_forecasts[StampText(forecast.header().stamp())] = forecast;
      });

  // Discovery across vendors first, so that a failure says which half broke.
  ASSERT_TRUE(listener.WaitForOutput("1 forecast writer(s) matched", 10.0))
      << "the Cyclone listener never matched the server's forecast writer\n--- listener:\n"
      << listener.Output() << "--- server:\n"
      << server.Output();

  PlayReach(participant, device);
  ASSERT_FALSE(HasFatalFailure());

  const auto listener_exit = listener.WaitForExit(15.0);
  const std::string listener_output = listener.Output();
  EXPECT_EQ(listener_exit.value_or(-1), 0) << listener_output << "--- server:\n" << server.Output();

  // A Cyclone reader that joins after the reach gets the newest forecasts from the Fast DDS writer's
  // transient-local history, as a robot started late would.
  ChildProcess late_listener(
      {kBinDir + "/gazecast-cyclone-listener", "--domain", std::to_string(domain_), "--count", "3",
       "--device", device, "--timeout", "10", "--config", kCycloneConfig},
      dir_ / "late_listener.log");
  EXPECT_EQ(late_listener.WaitForExit(12.0).value_or(-1), 0) << late_listener.Output();
  EXPECT_GE(ParseForecastLines(late_listener.Output()).size(), 3u) << late_listener.Output();
  EXPECT_EQ(server.Stop(5.0), 0) << server.Output();

  const auto lines = ParseForecastLines(listener_output);
  ASSERT_GE(lines.size(), static_cast<size_t>(kWantedForecasts)) << listener_output;
  std::lock_guard<std::mutex> lock(fastdds_mutex);
  for (const auto& line : lines) {
    SCOPED_TRACE("listener line stamp=" + line.at("stamp"));
    EXPECT_EQ(line.at("device"), device);
    EXPECT_EQ(line.at("model"), "constant-velocity");
    EXPECT_EQ(line.at("variant"), "baseline");
    EXPECT_EQ(line.at("finite"), "yes");
    const int frames = std::stoi(line.at("frames"));
    EXPECT_GE(frames, 1);
    EXPECT_LE(frames, 45);                             // the constant velocity predictor's horizon
    EXPECT_GE(std::stoi(line.at("input_frames")), 8);  // the server's default minimum
    EXPECT_NEAR(std::stod(line.at("frame_period")), 1.0 / 30.0, 1e-3);

    // Field by field what Fast DDS decoded from the same sample: no misaligned or shifted member.
    const auto match = fastdds_forecasts.find(line.at("stamp"));
    ASSERT_NE(match, fastdds_forecasts.end()) << "no Fast DDS forecast with this stamp";
    const gazecast_msgs::msg::Forecast& forecast = match->second;
    EXPECT_EQ(std::stoul(line.at("input_frames")), forecast.input_frames());
    EXPECT_EQ(static_cast<size_t>(frames), forecast.frames().size());
    EXPECT_EQ(std::stoi(line.at("target")), forecast.target_object_id());
    EXPECT_NEAR(std::stod(line.at("p")), forecast.target_probability(), 1e-3);
    EXPECT_NEAR(std::stod(line.at("ttc")), forecast.time_to_contact(), 1e-3);
    EXPECT_EQ(line.at("hand"), forecast.moving_hand() == 0 ? "left" : "right");
    std::istringstream wrist_text(line.at("end_wrist"));
    const int wrist_offset = forecast.moving_hand() == 0 ? 0 : 63;
    for (int axis = 0; axis < 3; ++axis) {
      std::string coordinate;
      std::getline(wrist_text, coordinate, ',');
      EXPECT_NEAR(std::stod(coordinate), forecast.end_pose().joints()[wrist_offset + axis], 1e-3)
          << "axis " << axis;
      EXPECT_LT(std::abs(std::stod(coordinate)), 3.0);  // inside the server's workspace
    }
  }
}

TEST_F(CycloneInteropTest, FastDdsReceivesHandsFromCyclonePublisher) {
  const std::string device = "cyclone-hands";
  constexpr int kFrames = 20;

  std::mutex received_mutex;
  std::vector<gazecast_msgs::msg::Hands> received;
  gazecast::dds::DdsParticipant participant(dds_options_);
  gazecast::dds::TopicReader<gazecast_msgs::msg::HandsPubSubType> hands_reader(
      participant, gazecast::topic::kHands, "hands_reader",
      [&](const gazecast_msgs::msg::Hands& hands, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(received_mutex);
        received.push_back(hands);
      });

  ChildProcess publisher(
      {kBinDir + "/gazecast-cyclone-hands", "--domain", std::to_string(domain_), "--device", device,
       "--count", std::to_string(kFrames), "--rate", "200", "--wait", "15", "--config", kCycloneConfig},
      dir_ / "hands_publisher.log");
  ASSERT_TRUE(publisher.Started());
  EXPECT_EQ(publisher.WaitForExit(30.0).value_or(-1), 0) << publisher.Output();
  ASSERT_TRUE(WaitUntil(
      [&] {
        std::lock_guard<std::mutex> lock(received_mutex);
        return received.size() >= static_cast<size_t>(kFrames);
      },
      5.0))
      << "Fast DDS received " << received.size() << " of " << kFrames << " frames\n"
      << publisher.Output();

  std::lock_guard<std::mutex> lock(received_mutex);
  ASSERT_EQ(received.size(), static_cast<size_t>(kFrames));
  for (int i = 0; i < kFrames; ++i) {
    const gazecast_msgs::msg::Hands& hands = received[static_cast<size_t>(i)];
    SCOPED_TRACE("frame " + std::to_string(i));
    EXPECT_EQ(hands.device_id(), device);
    EXPECT_EQ(hands.header().frame_id(), gazecast::topic::kWorldFrame);
    EXPECT_GT(hands.header().stamp().sec(), 1600000000);  // a wall-clock stamp, decoded in place
    EXPECT_EQ(hands.frame_index(), static_cast<uint32_t>(i));
    // The pattern of client/cyclone/hands_publisher.c, to the bit: classic CDR aligns doubles to 8 bytes,
    // XCDR2 to 4, and after the strings of the header either mistake shifts every joint.
    for (int k = 0; k < 63; ++k) {
      ASSERT_EQ(hands.left()[k], 0.001 * k + i) << "left " << k;
      ASSERT_EQ(hands.right()[k], -0.001 * k - i) << "right " << k;
    }
    EXPECT_TRUE(hands.left_tracked());
    EXPECT_FALSE(hands.right_tracked());
    EXPECT_EQ(hands.left_confidence(), 0.25f);
    EXPECT_EQ(hands.right_confidence(), 0.75f);
  }
}

// A hostile publisher of another vendor: 100 000-byte device ids are refused with a counted reason, and the
// server's log never carries them whole.
TEST_F(CycloneInteropTest, AHugeDeviceIdFromCycloneIsRejectedCountedAndNotLogged) {
  constexpr int kFrames = 20;
  ChildProcess server(
      {kBinDir + "/gazecast-server", "--domain", std::to_string(domain_), "--model", "constant-velocity"},
      dir_ / "server.log");
  std::mutex status_mutex;
  unsigned long long too_long = 0, devices = 0;
  gazecast::dds::DdsParticipant participant(dds_options_);
  gazecast::dds::TopicReader<gazecast_msgs::msg::StatusPubSubType> status_reader(
      participant, gazecast::topic::kStatus, "status_reader",
      [&](const gazecast_msgs::msg::Status& status, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(status_mutex);
        devices = status.devices().size();
        for (const auto& r : status.rejections())
          if (r.reason() == "id_too_long") too_long = r.count();
      });
  ChildProcess publisher({kBinDir + "/gazecast-cyclone-hands", "--domain", std::to_string(domain_),
                          "--device", std::string(100000, 'x'), "--count", std::to_string(kFrames), "--rate",
                          "200", "--wait", "15", "--config", kCycloneConfig},
                         dir_ / "hands_publisher.log");
  ASSERT_EQ(publisher.WaitForExit(30.0).value_or(-1), 0) << publisher.Output();
  EXPECT_TRUE(WaitUntil(
      [&] {
        std::lock_guard<std::mutex> lock(status_mutex);
        return too_long == kFrames;
      },
      10.0))
      << too_long << " rejected as id_too_long\n"
      << server.Output();
  ASSERT_EQ(server.Stop(10), 0) << server.Output();
  {
    std::lock_guard<std::mutex> lock(status_mutex);
    EXPECT_EQ(devices, 0u);
  }
  const std::string log = server.Output();
  EXPECT_NE(log.find("id_too_long"), std::string::npos) << log;
  EXPECT_NE(log.find("0 samples accepted, " + std::to_string(kFrames) + " rejected"), std::string::npos)
      << log;
  std::istringstream lines(log);
  std::string line;
  while (std::getline(lines, line)) EXPECT_LT(line.size(), 300u) << line.substr(0, 300);
}

}  // namespace
