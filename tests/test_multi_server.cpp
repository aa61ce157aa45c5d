// Several prediction servers on one domain share the devices: every forecast comes from exactly one server,
// and when one is killed the others take its devices over within 2 s, with no client restarted.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>

#include "child_process.hpp"
#include "gazecast/dds/convert.hpp"
#include "gazecast/dds/endpoints.hpp"
#include "gazecast/dds/topics.hpp"
#include "gazecast_msgs/msg/ForecastPubSubTypes.h"
#include "gazecast_msgs/msg/StatusPubSubTypes.h"
#include "peer_directory.hpp"

namespace gazecast {
namespace {

namespace fs = std::filesystem;
using testing::Bin;
using testing::ChildProcess;

struct Received {
  std::string server, device;
  int64_t stamp_ns = 0;
  double at = 0;  // receive time, wall clock s
};

// Forecasts and statuses as a client on the bus sees them.
class Observer {
 public:
  explicit Observer(dds::DdsParticipant& p)
      : forecasts_(p, topic::kForecast, "forecast_reader",
                   [this](const gazecast_msgs::msg::Forecast& f, const auto&) {
                     std::lock_guard<std::mutex> lock(mutex_);
                     forecasts_seen_.push_back(
                         {f.server_id(), f.device_id(),
                          int64_t{f.header().stamp().sec()} * 1000000000 + f.header().stamp().nanosec(),
                          dds::WallClockSeconds()});
                   }),
        status_(p, topic::kStatus, "status_reader", [this](const gazecast_msgs::msg::Status& s, const auto&) {
          std::lock_guard<std::mutex> lock(mutex_);
          live_[s.server_id()].push_back({dds::WallClockSeconds(), s.live_servers()});
        }) {}

  std::vector<Received> Forecasts() {
    std::lock_guard<std::mutex> lock(mutex_);
    return forecasts_seen_;
  }
  // The first time after `since` that `server` reported exactly `live` as the live servers (0: never).
  double FirstReport(const std::string& server, const std::vector<std::string>& live, double since) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [at, reported] : live_[server])
      if (at >= since && reported == live) return at;
    return 0;
  }
  bool WaitForReport(const std::string& server, const std::vector<std::string>& live, double seconds) {
    const double deadline = dds::WallClockSeconds() + seconds;
    while (dds::WallClockSeconds() < deadline) {
      if (FirstReport(server, live, 0) > 0) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }

 private:
  std::mutex mutex_;
  std::vector<Received> forecasts_seen_;
  std::map<std::string, std::vector<std::pair<double, std::vector<std::string>>>> live_;
  dds::TopicReader<gazecast_msgs::msg::ForecastPubSubType> forecasts_;
  dds::TopicReader<gazecast_msgs::msg::StatusPubSubType> status_;
};

std::string Owner(const std::vector<std::string>& servers, const std::string& device) {
  std::string owner;
  uint64_t best = 0;
  for (const auto& s : servers)
    if (owner.empty() || server::RendezvousScore(s, device) > best)
      owner = s, best = server::RendezvousScore(s, device);
  return owner;
}

TEST(MultiServer, TwoServersShareEightDevicesAndTheSurvivorTakesOverWithinTwoSeconds) {
  const fs::path dir = fs::temp_directory_path() / ("gazecast_multi_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const int domain = testing::UniqueDomain(23);
  const std::vector<std::string> servers = {"server-a", "server-b"};
  std::vector<std::string> devices;
  for (int d = 1; d <= 8; ++d) devices.push_back("glasses-0" + std::to_string(d));
  std::map<std::string, int> owned;
  for (const auto& d : devices) ++owned[Owner(servers, d)];
  ASSERT_EQ(owned.size(), 2u) << "the hash must give each server some of the devices";

  dds::DdsOptions options;
  options.domain_id = domain;
  dds::DdsParticipant participant(options);
  Observer observer(participant);
  std::vector<std::unique_ptr<ChildProcess>> running;
  for (const auto& id : servers) {
    const std::string config = (dir / (id + ".json")).string();
    std::ofstream(config) << "{\"server_id\": \"" << id << "\"}";
    running.push_back(std::make_unique<ChildProcess>(
        Bin("gazecast-server"),
        std::vector<std::string>{"--config", config, "--domain", std::to_string(domain), "--model",
                                 "constant-velocity"},
        (dir / (id + ".txt")).string()));
  }
  for (const auto& id : servers)
    ASSERT_TRUE(observer.WaitForReport(id, servers, 20)) << id << " never saw both servers";

  ChildProcess player(Bin("gazecast-player"),
                      {"--domain", std::to_string(domain), "--synth-subjects", "2", "--trials", "5",
                       "--devices", "8", "--speed", "1", "--readers", "2"},
                      (dir / "player.txt").string());
  // Kill server-a once both have forecast for a while.
  const double deadline = dds::WallClockSeconds() + 30;
  auto forecasts_from = [&](const std::string& server) {
    int n = 0;
    for (const auto& f : observer.Forecasts()) n += f.server == server;
    return n;
  };
  while ((forecasts_from("server-a") < 20 || forecasts_from("server-b") < 20) &&
         dds::WallClockSeconds() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_GE(forecasts_from("server-a"), 20);
  const double killed_at = dds::WallClockSeconds();
  running[0]->Stop(0.0, SIGKILL);
  ASSERT_EQ(player.Wait(90), 0) << player.Output();
  EXPECT_TRUE(observer.WaitForReport("server-b", {"server-b"}, 5));
  running[1]->Stop(10);

  const double taken_over = observer.FirstReport("server-b", {"server-b"}, killed_at);
  ASSERT_GT(taken_over, 0) << "server-b never reported itself alone";
  std::printf("server-b took server-a's devices over %.2f s after the kill\n", taken_over - killed_at);
  EXPECT_LE(taken_over - killed_at, 2.0);

  std::set<std::pair<std::string, int64_t>> keys;
  std::set<std::string> taken_devices;
  int before = 0, after = 0;
  for (const auto& f : observer.Forecasts()) {
    EXPECT_TRUE(keys.insert({f.device, f.stamp_ns}).second) << f.device << " forecast twice for one input";
    if (f.at < killed_at) {
      EXPECT_EQ(f.server, Owner(servers, f.device)) << f.device;
      ++before;
    } else if (f.at > taken_over) {
      EXPECT_EQ(f.server, "server-b");
      if (Owner(servers, f.device) == "server-a") taken_devices.insert(f.device);
      ++after;
    }
  }
  EXPECT_GT(before, 40);
  EXPECT_GT(after, 40);
  EXPECT_EQ(static_cast<int>(taken_devices.size()), owned["server-a"])
      << "every device of server-a forecast again";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gazecast
