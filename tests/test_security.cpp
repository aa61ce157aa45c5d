// DDS Security over loopback (docs/security.md), with credentials made by scripts/make-dds-security.sh: the
// demo path works; a participant without credentials gets nothing and is not heard; a role may do only what
// its permissions grant; and the traffic on the wire never shows a device id. Each guard is checked with
// security off as well, where it must fail: that is what it guards against.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <linux/if_packet.h>
#include <net/ethernet.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <regex>
#include <set>
#include <thread>

#include "child_process.hpp"
#include "recording.hpp"

namespace gazecast {
namespace {

namespace fs = std::filesystem;
using testing::Bin;
using testing::ChildProcess;
using testing::RecordedSamples;
using testing::UniqueDomain;

uint64_t Counter(const std::string& text, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex("(\\d+) " + name))) return 0;
  return std::stoull(m[1]);
}

// Every frame on the loopback interface while it lives, kept whole (AF_PACKET; needs CAP_NET_RAW).
class LoopbackCapture {
 public:
  LoopbackCapture() {
    fd_ = ::socket(AF_PACKET, SOCK_RAW, htons(ETH_P_ALL));
    if (fd_ < 0) return;
    sockaddr_ll address{};
    address.sll_family = AF_PACKET;
    address.sll_protocol = htons(ETH_P_ALL);
    address.sll_ifindex = static_cast<int>(::if_nametoindex("lo"));
    timeval timeout{0, 100000};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
      ::close(fd_);
      fd_ = -1;
      return;
    }
    thread_ = std::thread([this] {
      std::vector<char> frame(70000);
      while (!stop_) {
        const ssize_t n = ::recv(fd_, frame.data(), frame.size(), 0);
        if (n > 0) bytes_.append(frame.data(), static_cast<size_t>(n));
      }
    });
  }
  ~LoopbackCapture() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    if (fd_ >= 0) ::close(fd_);
  }
  bool Open() const { return fd_ >= 0; }
  // Stops capturing and returns what was seen.
  const std::string& Stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    return bytes_;
  }

 private:
  int fd_ = -1;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::string bytes_;
};

class SecurityTest : public ::testing::TestWithParam<bool> {
 protected:
  static void SetUpTestSuite() {
    credentials_ = fs::temp_directory_path() / ("gazecast_security_" + std::to_string(::getpid()));
    fs::remove_all(credentials_);
    ChildProcess make(
        {"/bin/bash", GAZECAST_SOURCE_DIR "/scripts/make-dds-security.sh", credentials_.string()},
        credentials_.string() + ".txt");
    ASSERT_EQ(make.Wait(120), 0) << make.Output();
  }
  static void TearDownTestSuite() {
    fs::remove_all(credentials_);
    fs::remove(credentials_.string() + ".txt");
  }
  void SetUp() override {
    ASSERT_TRUE(fs::is_directory(credentials_)) << "no credentials";
    std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(test.begin(), test.end(), '/', '_');  // "Name/Open": one folder, not a folder in a folder
    dir_ = fs::temp_directory_path() / ("gazecast_security_" + std::to_string(::getpid()) + "_" + test);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    domain_ = std::to_string(UniqueDomain(31));
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  bool Secured() const { return GetParam(); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  // The program's arguments on this test's domain, with the credentials of `role` when secured.
  std::vector<std::string> Args(std::vector<std::string> args, const std::string& role = "") const {
    args.insert(args.end(), {"--domain", domain_});
    if (Secured()) args.insert(args.end(), {"--security", credentials_.string()});
    if (Secured() && !role.empty()) args.insert(args.end(), {"--role", role});
    return args;
  }
  ChildProcess Server(const std::string& role = "") const {
    return ChildProcess(Bin("gazecast-server"), Args({"--model", "constant-velocity"}, role),
                        Path("server.txt"));
  }

  static fs::path credentials_;
  fs::path dir_;
  std::string domain_;
};
fs::path SecurityTest::credentials_;

TEST_P(SecurityTest, TheDemoPathWorks) {
  ChildProcess server = Server();
  ChildProcess logger(Bin("gazecast-logger"), Args({"--out", Path("log.jsonl")}), Path("logger.txt"));
  ChildProcess robot(Bin("gazecast-robot"), Args({}), Path("robot.txt"));
  // The player waits for the server and the logger, which read the sensor topics; the robot reads only
  // forecasts and can match the server after the first reaches. With 3 trials per device it still sees
  // both devices' later ones.
  ChildProcess player(Bin("gazecast-player"),
                      Args({"--synth-subjects", "1", "--trials", "3", "--devices", "2", "--speed", "3",
                            "--readers", "2", "--wait-for-server", "60"}),
                      Path("player.txt"));
  ASSERT_EQ(player.Wait(90), 0) << player.Output();
  EXPECT_TRUE(testing::WaitForEveryForecast(Path("log.jsonl"), 30)) << server.Output();
  EXPECT_EQ(robot.Stop(10), 0) << robot.Output();
  EXPECT_EQ(logger.Stop(10), 0) << logger.Output();
  ASSERT_EQ(server.Stop(10), 0) << server.Output();
  EXPECT_EQ(Counter(server.Output(), "rejected"), 0u) << server.Output();
  EXPECT_GT(Counter(server.Output(), "forecasts"), 0u) << server.Output();
  EXPECT_NE(logger.Output().find(" 0 gaps"), std::string::npos) << logger.Output();
  EXPECT_EQ(RecordedSamples(Path("log.jsonl"), "forecast").size(), Counter(server.Output(), "forecasts"));
  EXPECT_NE(robot.Output().find("2 device(s)"), std::string::npos) << robot.Output();
}

// An outsider: a logger and a player with no credentials beside a secured server and a secured logger.
TEST_P(SecurityTest, AParticipantWithoutCredentialsGetsNoForecastAndIsNotHeard) {
  ChildProcess server = Server();
  ChildProcess logger(Bin("gazecast-logger"), Args({"--out", Path("log.jsonl")}), Path("logger.txt"));
  ChildProcess outsider_logger(Bin("gazecast-logger"), {"--domain", domain_, "--out", Path("outsider.jsonl")},
                               Path("outsider_logger.txt"));
  // Open, every player waits for all three readers: any two of them could be the loggers, matched before the
  // server. Secured, the outsider finds only its own logger, and the authorised player all but that one.
  const std::string readers = Secured() ? "2" : "3";
  // A device of its own: the authorised player starts as soon as this one ends, and samples of one device
  // with stamps older than its last are rejected (time_backwards).
  ChildProcess outsider(
      Bin("gazecast-player"),
      {"--domain", domain_, "--synth-subjects", "1", "--trials", "1", "--devices", "1", "--device-prefix",
       "outsider-", "--speed", "3", "--readers", readers, "--wait-for-server", Secured() ? "5" : "60"},
      Path("outsider.txt"));
  ASSERT_EQ(outsider.Wait(60), 0) << outsider.Output();
  // Then an authorised sensor, so that the server has forecasts to keep from the outsider.
  ChildProcess player(Bin("gazecast-player"),
                      Args({"--synth-subjects", "1", "--trials", "1", "--devices", "1", "--speed", "3",
                            "--seed", "4", "--readers", readers, "--wait-for-server", "60"}),
                      Path("player.txt"));
  ASSERT_EQ(player.Wait(90), 0) << player.Output();
  EXPECT_TRUE(testing::WaitForEveryForecast(Path("log.jsonl"), 30)) << server.Output();
  EXPECT_EQ(logger.Stop(10), 0) << logger.Output();
  EXPECT_EQ(outsider_logger.Stop(10), 0) << outsider_logger.Output();
  ASSERT_EQ(server.Stop(10), 0) << server.Output();

  auto sent = [](const std::string& output) {
    return Counter(output, "hands") + Counter(output, "gaze") + Counter(output, "objects");
  };
  ASSERT_GT(Counter(outsider.Output(), "hands"), 0u) << outsider.Output();
  const uint64_t accepted = Counter(server.Output(), "samples accepted");
  const size_t outsider_forecasts = RecordedSamples(Path("outsider.jsonl"), "forecast").size();
  if (Secured()) {
    EXPECT_EQ(outsider_forecasts, 0u);
    EXPECT_TRUE(RecordedSamples(Path("outsider.jsonl"), "status").empty());
    EXPECT_NE(outsider.Output().find("1 of 2 subscriber(s) matched"), std::string::npos) << outsider.Output();
    EXPECT_EQ(accepted, sent(player.Output())) << server.Output();
    EXPECT_FALSE(RecordedSamples(Path("log.jsonl"), "forecast").empty());
    EXPECT_TRUE(RecordedSamples(Path("log.jsonl"), "hands").size() == Counter(player.Output(), "hands"))
        << "the secured logger heard only the authorised sensor";
  } else {  // what security guards against
    EXPECT_GT(outsider_forecasts, 0u);
    EXPECT_EQ(outsider.Output().find("playing anyway"), std::string::npos) << outsider.Output();
    EXPECT_EQ(accepted, sent(player.Output()) + sent(outsider.Output())) << server.Output();
  }
}

// Only the server's permissions let a participant publish forecasts, only a sensor's hands.
TEST_P(SecurityTest, ALoggersPermissionsPublishNeitherHandsNorForecasts) {
  if (!Secured()) {  // what permissions guard against: anyone publishes hands the server believes
    ChildProcess server = Server();
    ChildProcess player(Bin("gazecast-player"),
                        Args({"--synth-subjects", "1", "--trials", "1", "--speed", "3", "--readers", "1",
                              "--wait-for-server", "60"}),
                        Path("player.txt"));
    EXPECT_EQ(player.Wait(60), 0) << player.Output();
    ASSERT_EQ(server.Stop(10), 0) << server.Output();
    EXPECT_GT(Counter(server.Output(), "samples accepted"), 0u) << server.Output();
    return;
  }
  ChildProcess player(Bin("gazecast-player"),
                      Args({"--synth-subjects", "1", "--trials", "1", "--readers", "0"}, "logger"),
                      Path("player.txt"));
  EXPECT_NE(player.Wait(60), 0) << player.Output();
  EXPECT_NE(
      player.Output().find("cannot write rt/gazecast/hands: the DDS Security permissions of role 'logger'"),
      std::string::npos)
      << player.Output();
  ChildProcess server = Server("logger");
  EXPECT_NE(server.Wait(60), 0) << server.Output();
  EXPECT_NE(server.Output().find("of role 'logger' do not allow it"), std::string::npos) << server.Output();
  ChildProcess robot(Bin("gazecast-robot"), Args({"--duration", "1"}, "sensor"), Path("robot.txt"));
  EXPECT_NE(robot.Wait(60), 0) << robot.Output();
  EXPECT_NE(robot.Output().find("of role 'sensor' do not allow it"), std::string::npos) << robot.Output();
}

// The capture sees every program on lo, so the device id is one no other program uses.
TEST_P(SecurityTest, TheWireNeverShowsADeviceId) {
  const std::string device_prefix = "wire-" + std::to_string(::getpid()) + (Secured() ? "-s" : "-o");
  LoopbackCapture capture;
  ASSERT_TRUE(capture.Open()) << "a raw socket on lo needs CAP_NET_RAW (run the tests as root)";
  ChildProcess server = Server();
  ChildProcess logger(Bin("gazecast-logger"), Args({"--out", Path("log.jsonl")}), Path("logger.txt"));
  ChildProcess player(Bin("gazecast-player"),
                      Args({"--synth-subjects", "1", "--trials", "1", "--devices", "1", "--device-prefix",
                            device_prefix, "--speed", "3", "--readers", "2", "--wait-for-server", "60"}),
                      Path("player.txt"));
  ASSERT_EQ(player.Wait(90), 0) << player.Output();
  EXPECT_TRUE(testing::WaitForEveryForecast(Path("log.jsonl"), 30)) << server.Output();
  logger.Stop(10);
  ASSERT_EQ(server.Stop(10), 0) << server.Output();
  const std::string& wire = capture.Stop();
  ASSERT_GT(wire.size(), 100000u) << "the capture saw no traffic";
  ASSERT_FALSE(RecordedSamples(Path("log.jsonl"), "forecast").empty());
  const bool clear_text = wire.find(device_prefix + "01") != std::string::npos;
  EXPECT_EQ(clear_text, !Secured()) << wire.size() << " bytes captured";
}

INSTANTIATE_TEST_SUITE_P(SecurityOnAndOff, SecurityTest, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return info.param ? std::string("Secured") : std::string("Open");
                         });

}  // namespace
}  // namespace gazecast
