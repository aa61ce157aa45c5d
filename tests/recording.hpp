// Reading a gazecast-logger recording while the logger still writes it.
#pragma once

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

namespace gazecast::testing {

// The samples of `topic` in the recording; a line being written may be cut short and is skipped.
inline std::vector<nlohmann::json> RecordedSamples(const std::string& recording, const std::string& topic) {
  std::vector<nlohmann::json> samples;
  std::ifstream in(recording);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    auto j = nlohmann::json::parse(line, nullptr, false);
    if (!j.is_discarded() && j["topic"] == topic) samples.push_back(j["sample"]);
  }
  return samples;
}

// Once the input has stopped: waits until two more statuses have arrived and the newest counts as many
// published forecasts as the recording holds, which is when every forecast has reached the logger.
inline bool WaitForEveryForecast(const std::string& recording, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  const size_t statuses_before = RecordedSamples(recording, "status").size();
  for (;;) {
    const auto statuses = RecordedSamples(recording, "status");
    if (statuses.size() >= statuses_before + 2 &&
        statuses.back()["forecasts_published"].get<size_t>() == RecordedSamples(recording, "forecast").size())
      return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

}  // namespace gazecast::testing
