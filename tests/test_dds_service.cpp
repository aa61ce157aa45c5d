// The service over a real DDS bus on loopback: gazecast-server, -player, -robot and -logger as processes.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "child_process.hpp"
#include "recording.hpp"

namespace gazecast {
namespace {

using testing::Bin;
using testing::ChildProcess;
using testing::UniqueDomain;

namespace fs = std::filesystem;

class DdsServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gazecast_dds_" + std::to_string(getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  std::vector<nlohmann::json> Lines(const std::string& path, const std::string& topic) const {
    std::vector<nlohmann::json> lines;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line))
      if (!line.empty()) {
        auto j = nlohmann::json::parse(line);
        if (j["topic"] == topic) lines.push_back(j);
      }
    return lines;
  }

  fs::path dir_;
};

uint64_t Counter(const std::string& text, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex("(\\d+) " + name))) return 0;
  return std::stoull(m[1]);
}

TEST_F(DdsServiceTest, SeveralDevicesGetForecastsOfTheRightSizeAndStamps) {
  const std::string domain = std::to_string(UniqueDomain(1));
  ChildProcess server(Bin("gazecast-server"), {"--domain", domain, "--model", "constant-velocity"},
                      Path("server.txt"));
  ChildProcess logger(Bin("gazecast-logger"),
                      {"--domain", domain, "--out", Path("log.jsonl"), "--duration", "60"},
                      Path("logger.txt"));
  ChildProcess robot(Bin("gazecast-robot"), {"--domain", domain, "--duration", "60"}, Path("robot.txt"));
  ChildProcess viz(Bin("gazecast-viz"),
                   {"--domain", domain, "--out", Path("viz"), "--duration", "60", "--every", "4"},
                   Path("viz.txt"));
  ChildProcess player(Bin("gazecast-player"),
                      {"--domain", domain, "--synth-subjects", "1", "--trials", "2", "--devices", "3",
                       "--speed", "3", "--readers", "3"},
                      Path("player.txt"));
  ASSERT_EQ(player.Wait(60), 0) << player.Output();
  EXPECT_TRUE(testing::WaitForEveryForecast(Path("log.jsonl"), 30)) << server.Output();
  EXPECT_EQ(robot.Stop(10), 0) << robot.Output();
  EXPECT_EQ(viz.Stop(20), 0) << viz.Output();
  EXPECT_EQ(logger.Stop(10), 0) << logger.Output();  // exit code 3 would mean a gap in a reliable stream
  ASSERT_EQ(server.Stop(10), 0) << server.Output();

  EXPECT_EQ(Counter(server.Output(), "rejected"), 0u) << server.Output();
  EXPECT_GT(Counter(server.Output(), "forecasts"), 0u) << server.Output();
  EXPECT_NE(logger.Output().find(" 0 gaps"), std::string::npos) << logger.Output();

  std::map<std::string, std::set<int64_t>> hand_stamps;  // device -> stamps in ns
  auto ns = [](const nlohmann::json& header) {
    return header["stamp"]["sec"].get<int64_t>() * 1000000000 + header["stamp"]["nanosec"].get<int64_t>();
  };
  for (const auto& l : Lines(Path("log.jsonl"), "hands"))
    hand_stamps[l["sample"]["device_id"]].insert(ns(l["sample"]["header"]));
  ASSERT_EQ(hand_stamps.size(), 3u);

  std::map<std::string, int> forecasts_per_device;
  for (const auto& l : Lines(Path("log.jsonl"), "forecast")) {
    const auto& f = l["sample"];
    const std::string device = f["device_id"];
    ++forecasts_per_device[device];
    EXPECT_EQ(f["model_id"], "constant-velocity");
    EXPECT_GE(f["input_frames"].get<int>(), 8);
    EXPECT_GE(f["frames"].size(), 1u);
    for (const auto& pose : f["frames"]) EXPECT_EQ(pose.size(), 126u);
    EXPECT_EQ(f["end_pose"].size(), 126u);
    EXPECT_TRUE(hand_stamps[device].count(ns(f["header"])))
        << "a forecast is stamped with an input frame's stamp";
    EXPECT_NEAR(f["frame_period"].get<double>(), 1.0 / 30.0, 1e-9);
  }
  EXPECT_EQ(forecasts_per_device.size(), 3u) << "every device gets forecasts";
  for (const auto& [device, n] : forecasts_per_device) EXPECT_GE(n, 2) << device;

  for (const std::string device : {"glasses-01", "glasses-02", "glasses-03"})
    EXPECT_NE(robot.Output().find(device + ": target"), std::string::npos) << robot.Output();
  EXPECT_FALSE(Lines(Path("log.jsonl"), "assist").empty());
  for (const std::string device : {"glasses-01", "glasses-02", "glasses-03"}) {
    EXPECT_TRUE(fs::exists(dir_ / "viz" / device / "frame_00001.png")) << viz.Output();
    EXPECT_GT(fs::file_size(dir_ / "viz" / (device + ".mp4")), 1000u) << viz.Output();
  }
  EXPECT_FALSE(Lines(Path("log.jsonl"), "status").empty());
}

TEST_F(DdsServiceTest, LateJoinerGetsTheLastForecastAndTheScene) {
  const std::string domain = std::to_string(UniqueDomain(2));
  ChildProcess server(Bin("gazecast-server"), {"--domain", domain, "--model", "constant-velocity"},
                      Path("server.txt"));
  // The player stays after playing, as a scene annotator would, so its scenes are there to be had.
  ChildProcess player(Bin("gazecast-player"),
                      {"--domain", domain, "--synth-subjects", "1", "--trials", "1", "--devices", "2",
                       "--speed", "3", "--linger", "30"},
                      Path("player.txt"));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (player.Output().find("gazecast-player: sent") == std::string::npos &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(player.Running()) << player.Output();
  // Everything has been published and acknowledged; a logger that joins now must still get forecasts and
  // scenes.
  ChildProcess late(Bin("gazecast-logger"),
                    {"--domain", domain, "--out", Path("late.jsonl"), "--duration", "3"}, Path("late.txt"));
  EXPECT_EQ(late.Wait(20), 0) << late.Output();
  EXPECT_EQ(player.Stop(10), 0);
  ASSERT_EQ(server.Stop(10), 0) << server.Output();
  std::set<std::string> forecast_devices, scene_devices;
  for (const auto& l : Lines(Path("late.jsonl"), "forecast"))
    forecast_devices.insert(l["sample"]["device_id"]);
  for (const auto& l : Lines(Path("late.jsonl"), "objects")) scene_devices.insert(l["sample"]["device_id"]);
  EXPECT_EQ(forecast_devices, (std::set<std::string>{"glasses-01", "glasses-02"}));
  EXPECT_EQ(scene_devices, (std::set<std::string>{"glasses-01", "glasses-02"}));
  EXPECT_TRUE(Lines(Path("late.jsonl"), "hands").empty()) << "sensor streams are volatile";
}

TEST_F(DdsServiceTest, BadInputsAreCountedAndTheServerKeepsServing) {
  const std::string domain = std::to_string(UniqueDomain(3));
  ChildProcess server(Bin("gazecast-server"), {"--domain", domain, "--model", "constant-velocity"},
                      Path("server.txt"));
  ChildProcess faulty(Bin("gazecast-player"),
                      {"--domain",
                       domain,
                       "--synth-subjects",
                       "1",
                       "--trials",
                       "2",
                       "--devices",
                       "2",
                       "--speed",
                       "3",
                       "--nan",
                       "0.05",
                       "--drop",
                       "0.05",
                       "--jitter",
                       "0.02",
                       "--clock-jump-every",
                       "40",
                       "--bad-frame-id",
                       "0.03"},
                      Path("faulty.txt"));
  ASSERT_EQ(faulty.Wait(60), 0) << faulty.Output();
  ASSERT_TRUE(server.Running()) << server.Output();
  ChildProcess logger(Bin("gazecast-logger"),
                      {"--domain", domain, "--out", Path("log.jsonl"), "--duration", "60"},
                      Path("logger.txt"));
  ChildProcess clean(Bin("gazecast-player"),
                     {"--domain", domain, "--synth-subjects", "1", "--trials", "1", "--devices", "1",
                      "--speed", "3", "--seed", "4", "--readers", "2"},
                     Path("clean.txt"));
  ASSERT_EQ(clean.Wait(60), 0) << clean.Output();
  EXPECT_TRUE(testing::WaitForEveryForecast(Path("log.jsonl"), 30)) << server.Output();
  logger.Stop(10);
  ASSERT_EQ(server.Stop(10), 0) << server.Output();

  const std::string out = server.Output();
  EXPECT_GT(Counter(out, "rejected"), 0u) << out;
  EXPECT_GT(Counter(out, "clock jumps"), 0u) << out;
  EXPECT_NE(out.find("non-finite"), std::string::npos) << out;
  EXPECT_NE(out.find("unknown frame_id"), std::string::npos) << out;
  EXPECT_NE(out.find("time went backwards"), std::string::npos) << out;
  EXPECT_FALSE(Lines(Path("log.jsonl"), "forecast").empty())
      << "clean input after bad input still gets forecasts";
  const auto statuses = Lines(Path("log.jsonl"), "status");
  ASSERT_FALSE(statuses.empty());
  EXPECT_GT(statuses.back()["sample"]["samples_rejected"].get<uint64_t>(), 0u);
}

TEST_F(DdsServiceTest, ABadConfigIsRefusedWithTheKeyNamed) {
  std::ofstream(Path("bad.json")) << R"({"min_input_frames": "eight"})";
  ChildProcess server(Bin("gazecast-server"), {"--config", Path("bad.json")}, Path("server.txt"));
  EXPECT_EQ(server.Wait(10), 1);
  EXPECT_NE(server.Output().find("\"min_input_frames\" must be an integer"), std::string::npos)
      << server.Output();
}

}  // namespace
}  // namespace gazecast
