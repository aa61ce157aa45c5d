// Trial JSON text (docs/trial-format.md): a trial, or std::exception naming what is wrong; never a crash.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "gazecast/core/trial_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const gazecast::Trial trial = gazecast::TrialFromJsonText(text, "fuzz");
    gazecast::TrialFromJsonText(gazecast::TrialToJsonText(trial), "fuzz round trip");
  } catch (const std::exception&) {
  }
  return 0;
}
