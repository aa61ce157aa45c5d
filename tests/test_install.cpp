// The install, moved to another folder: the server, player and logger run from there and serve
// forecasts, the shipped model loads, $GAZECAST_DATA_DIR wins, and an out-of-tree program built against
// the installed CMake package (examples/) receives forecasts.
#include <gtest/gtest.h>

#include "install_tree.hpp"

namespace gazecast {
namespace {

using testing::ChildProcess;
using testing::UniqueDomain;
using InstallTest = testing::InstalledTreeTest;

TEST_F(InstallTest, MovedInstallServesForecasts) {
  const std::string domain = std::to_string(UniqueDomain(11));
  ChildProcess server(Program("gazecast-server"), {"--domain", domain, "--model", "constant-velocity"},
                      Path("server.txt"));
  ChildProcess logger(Program("gazecast-logger"), {"--domain", domain, "--out", Path("log.jsonl")},
                      Path("logger.txt"));
  ChildProcess player(Program("gazecast-player"),
                      {"--domain", domain, "--synth-subjects", "1", "--trials", "1", "--devices", "2",
                       "--speed", "3", "--readers", "2"},
                      Path("player.txt"));
  ASSERT_EQ(player.Wait(60), 0) << player.Output();
  EXPECT_TRUE(WaitForForecasts(Path("log.jsonl"), {"glasses-01", "glasses-02"}, 30)) << logger.Output();
  EXPECT_EQ(logger.Stop(10), 0) << logger.Output();  // 3: a gap in a reliable stream
  ASSERT_EQ(server.Stop(10), 0) << server.Output();
  EXPECT_NE(logger.Output().find(" 0 gaps"), std::string::npos) << logger.Output();
  for (const auto& f : Samples(Path("log.jsonl"), "forecast")) EXPECT_EQ(f["model_id"], "constant-velocity");
}

TEST_F(InstallTest, MovedInstallLoadsTheShippedModel) {
  const std::string domain = std::to_string(UniqueDomain(12));
  ChildProcess server(Program("gazecast-server"), {"--domain", domain}, Path("server.txt"));
  ChildProcess logger(Program("gazecast-logger"), {"--domain", domain, "--out", Path("log.jsonl")},
                      Path("logger.txt"));
  ChildProcess player(Program("gazecast-player"),
                      {"--domain", domain, "--synth-subjects", "1", "--trials", "1", "--devices", "1",
                       "--speed", "3", "--readers", "2"},
                      Path("player.txt"));
  ASSERT_EQ(player.Wait(60), 0) << player.Output();
  EXPECT_TRUE(WaitForForecasts(Path("log.jsonl"), {"glasses-01"}, 30)) << server.Output();
  logger.Stop(10);
  ASSERT_EQ(server.Stop(10), 0) << server.Output();
  EXPECT_NE(server.Output().find("model default"), std::string::npos) << server.Output();
  const auto forecasts = Samples(Path("log.jsonl"), "forecast");
  ASSERT_FALSE(forecasts.empty());
  EXPECT_NE(forecasts.front()["model_id"], "constant-velocity");
  EXPECT_FALSE(forecasts.front()["model_id"].get<std::string>().empty());
}

TEST_F(InstallTest, DataDirFromTheEnvironmentWins) {
  const std::string empty = Path("no-data");
  std::filesystem::create_directories(empty);
  ::setenv("GAZECAST_DATA_DIR", empty.c_str(), 1);
  ChildProcess server(Program("gazecast-server"), {"--domain", std::to_string(UniqueDomain(13))},
                      Path("server.txt"));
  ::unsetenv("GAZECAST_DATA_DIR");
  EXPECT_NE(server.Wait(30), 0);
  EXPECT_NE(server.Output().find(empty + "/models/gazecast-default.safetensors"), std::string::npos)
      << server.Output();
}

TEST_F(InstallTest, OutOfTreeConsumerReceivesForecasts) {
  ChildProcess configure(
      {GAZECAST_CMAKE, "-S", GAZECAST_SOURCE_DIR "/examples", "-B", Path("examples"), "-G", "Ninja",
       "-DCMAKE_PREFIX_PATH=" + prefix_.string(), "-DCMAKE_CXX_FLAGS=" GAZECAST_EXAMPLE_FLAGS},
      Path("configure.txt"));
  ASSERT_EQ(configure.Wait(120), 0) << configure.Output();
  ChildProcess build({GAZECAST_CMAKE, "--build", Path("examples")}, Path("build.txt"));
  ASSERT_EQ(build.Wait(240), 0) << build.Output();

  const std::string domain = std::to_string(UniqueDomain(14));
  ChildProcess server(Program("gazecast-server"), {"--domain", domain, "--model", "constant-velocity"},
                      Path("server.txt"));
  ChildProcess counter(Path("examples/gazecast-forecast-counter"),
                       {"--domain", domain, "--qos", QosFile(), "--count", "5", "--timeout", "60"},
                       Path("counter.txt"));
  ASSERT_TRUE(counter.WaitForOutput("matched", 60)) << counter.Output() << server.Output();
  ChildProcess player(Program("gazecast-player"),
                      {"--domain", domain, "--synth-subjects", "1", "--trials", "1", "--devices", "1",
                       "--speed", "3", "--linger", "30"},
                      Path("player.txt"));
  EXPECT_EQ(counter.Wait(90), 0) << counter.Output();
  EXPECT_NE(counter.Output().find("forecasts from 1 device(s)"), std::string::npos) << counter.Output();
  ChildProcess probe(Path("examples/gazecast-status-probe"),
                     {"--domain", domain, "--qos", QosFile(), "--device", "glasses-01", "--timeout", "30"},
                     Path("probe.txt"));
  EXPECT_EQ(probe.Wait(40), 0) << probe.Output();
  EXPECT_NE(probe.Output().find("glasses-01"), std::string::npos) << probe.Output();
  player.Stop(10);
  ASSERT_EQ(server.Stop(10), 0) << server.Output();
}

}  // namespace
}  // namespace gazecast
