// server.json (docs/service.md): a config, or std::invalid_argument naming the key; never a crash.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "server_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    gazecast::server::ParseServerConfig(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
