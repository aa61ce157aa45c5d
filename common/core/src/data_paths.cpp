#include "gazecast/core/data_paths.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace gazecast {
namespace {

namespace fs = std::filesystem;

const char* Env(const char* name) {
  const char* value = std::getenv(name);
  return value && *value ? value : nullptr;
}

}  // namespace

std::string ExecutableDir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (error)
    throw std::runtime_error("cannot find the running executable (/proc/self/exe): " + error.message());
  return exe.parent_path().string();
}

std::string DataDir() {
  if (const char* dir = Env("GAZECAST_DATA_DIR")) return dir;
  return (fs::path(ExecutableDir()).parent_path() / "share" / "gazecast").string();
}

std::string ConfigDir() {
  if (const char* dir = Env("GAZECAST_CONFIG_DIR")) return dir;
  return (fs::path(DataDir()) / "config").string();
}

std::string DefaultModelPath() {
  if (const char* file = Env("GAZECAST_MODEL")) return file;
  return (fs::path(DataDir()) / "models" / "gazecast-default.safetensors").string();
}

}  // namespace gazecast
