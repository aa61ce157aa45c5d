// The Debian packages (cpack -G DEB): the runtime package declares the shared libraries its programs load
// and runs from where its files are unpacked; the dev package carries the library, headers and CMake package.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "child_process.hpp"

namespace gazecast {
namespace {

using testing::ChildProcess;
namespace fs = std::filesystem;

class PackageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* name :
         {"GAZECAST_DATA_DIR", "GAZECAST_CONFIG_DIR", "GAZECAST_MODEL", "FASTRTPS_DEFAULT_PROFILES_FILE"})
      ::unsetenv(name);
    dir_ = fs::temp_directory_path() / ("gazecast_package_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ChildProcess cpack(
        {GAZECAST_CPACK, "--config", GAZECAST_BUILD_DIR "/CPackConfig.cmake", "-B", Path("out")},
        Path("cpack.txt"));
    ASSERT_EQ(cpack.Wait(240), 0) << cpack.Output();
    for (const auto& entry : fs::directory_iterator(dir_ / "out")) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("gazecast-dev_", 0) == 0)
        dev_ = entry.path().string();
      else if (name.rfind("gazecast_", 0) == 0 && entry.path().extension() == ".deb")
        runtime_ = entry.path().string();
    }
    ASSERT_FALSE(runtime_.empty()) << cpack.Output();
    ASSERT_FALSE(dev_.empty()) << cpack.Output();
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  // The output of dpkg-deb with these arguments.
  std::string DpkgDeb(std::vector<std::string> args, const std::string& log) const {
    args.insert(args.begin(), "/usr/bin/dpkg-deb");
    ChildProcess dpkg(args, Path(log));
    EXPECT_EQ(dpkg.Wait(60), 0) << dpkg.Output();
    return dpkg.Output();
  }

  fs::path dir_;
  std::string runtime_, dev_;
};

TEST_F(PackageTest, RuntimePackageDeclaresItsLibraries) {
  const std::string depends = DpkgDeb({"--field", runtime_, "Depends"}, "depends.txt");
  for (const char* library :
       {"libfastrtps2\\.9", "libfastcdr1", "libopencv-core[0-9]+", "libopencv-imgcodecs[0-9]+",
        "libopencv-videoio[0-9]+", "libstdc\\+\\+6", "libc6"})
    EXPECT_TRUE(std::regex_search(depends, std::regex("(^|, )" + std::string(library) + "( |,|$)")))
        << library << " missing from: " << depends;
}

TEST_F(PackageTest, UnpackedRuntimePackageStartsWithTheShippedModel) {
  DpkgDeb({"--extract", runtime_, Path("root")}, "extract.txt");
  ChildProcess server(Path("root/usr/bin/gazecast-server"),
                      {"--domain", std::to_string(testing::UniqueDomain(21))}, Path("server.txt"));
  EXPECT_TRUE(server.WaitForOutput("model default", 60)) << server.Output();
  EXPECT_EQ(server.Stop(10), 0) << server.Output();
}

TEST_F(PackageTest, DevPackageHoldsTheMessageLibraryAndItsCMakePackage) {
  const std::string contents = DpkgDeb({"--contents", dev_}, "contents.txt");
  for (const char* file :
       {"./usr/lib/libgazecast_msgs.a", "./usr/include/gazecast_msgs/gazecast_msgs/msg/Forecast.h",
        "./usr/include/gazecast_msgs/std_msgs/msg/Header.h",
        "./usr/lib/cmake/gazecast_msgs/gazecast_msgsConfig.cmake",
        "./usr/lib/cmake/gazecast_msgs/gazecast_msgsTargets.cmake",
        "./usr/share/gazecast/idl/gazecast_msgs/msg/Forecast.idl",
        "./usr/share/gazecast/ros2/gazecast_msgs/package.xml"})
    EXPECT_NE(contents.find(std::string(file) + "\n"), std::string::npos) << file << " missing from:\n"
                                                                          << contents;
  EXPECT_NE(DpkgDeb({"--field", dev_, "Depends"}, "dev_depends.txt").find("libfastrtps-dev"),
            std::string::npos);
}

}  // namespace
}  // namespace gazecast
