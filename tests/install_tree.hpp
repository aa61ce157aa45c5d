// An installed gazecast, moved: `cmake --install` of this build into a temporary prefix, which is then
// renamed, so that nothing found later can come from where it was installed, nor from the build tree.
// Tests start programs from there (ChildProcess) and read what the logger recorded.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "recording.hpp"

namespace gazecast::testing {

class InstalledTreeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // Whatever the caller's environment says, the programs must find their data by themselves.
    for (const char* name :
         {"GAZECAST_DATA_DIR", "GAZECAST_CONFIG_DIR", "GAZECAST_MODEL", "FASTRTPS_DEFAULT_PROFILES_FILE"})
      ::unsetenv(name);
    dir_ = std::filesystem::temp_directory_path() /
           ("gazecast_install_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    ChildProcess install({GAZECAST_CMAKE, "--install", GAZECAST_BUILD_DIR, "--prefix", Path("staged")},
                         Path("install.txt"));
    ASSERT_EQ(install.Wait(120), 0) << install.Output();
    std::filesystem::rename(dir_ / "staged", dir_ / "moved");
    prefix_ = dir_ / "moved";
  }
  void TearDown() override {
    if (!HasFailure()) std::filesystem::remove_all(dir_);
  }

  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::string Installed(const std::string& relative) const { return (prefix_ / relative).string(); }
  std::string Program(const std::string& name) const { return Installed("bin/" + name); }
  std::string QosFile() const { return Installed("share/gazecast/config/gazecast_qos.xml"); }

  // The samples of `topic` in a logger's recording (JSON lines).
  static std::vector<nlohmann::json> Samples(const std::string& recording, const std::string& topic) {
    return RecordedSamples(recording, topic);
  }

  // Polls the recording until forecasts of every device in `devices` are in it, or `seconds` pass.
  static bool WaitForForecasts(const std::string& recording, const std::set<std::string>& devices,
                               double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (;;) {
      std::set<std::string> seen;
      for (const auto& f : Samples(recording, "forecast")) seen.insert(f["device_id"].get<std::string>());
      if (seen == devices) return true;
      if (std::chrono::steady_clock::now() >= deadline) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }

  std::filesystem::path dir_, prefix_;
};

}  // namespace gazecast::testing
