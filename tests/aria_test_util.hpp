// Helpers shared by the test_aria_* tests: fixture paths and scratch files.
#pragma once

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <string>

namespace gazecast::aria::test {

inline std::string Fixture(const std::string& relative) {
  return std::string(GAZECAST_TEST_DATA) + "/aria_mps/" + relative;
}

// Data rows of a CSV: its non-blank lines minus the header.
inline size_t DataRows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  size_t lines = 0;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) ++lines;
  return lines - 1;
}

// A fresh folder under the system temp dir, removed with the object.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("gazecast_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  std::string Write(const std::string& name, const std::string& text) const {
    const auto file = path_ / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file.string();
  }
  std::string Path(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace gazecast::aria::test
