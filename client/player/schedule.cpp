#include "schedule.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "gazecast/dds/message_json.hpp"

namespace gazecast::player {

std::string DeviceName(const ScheduleOptions& options, int index) {
  char suffix[16];
  std::snprintf(suffix, sizeof(suffix), "%02d", index + 1);
  return options.device_prefix + suffix;
}

std::vector<Event> ScheduleTrials(const std::vector<Trial>& trials, const ScheduleOptions& options) {
  if (options.devices < 1) throw std::invalid_argument("--devices must be at least 1");
  std::vector<Event> events;
  for (int d = 0; d < options.devices; ++d) {
    const std::string device = DeviceName(options, d);
    double start = options.start_spread_s * d / options.devices;
    uint32_t frame_index = 0;
    int played = 0;
    for (size_t i = static_cast<size_t>(d); i < trials.size(); i += static_cast<size_t>(options.devices)) {
      if (options.trials_per_device > 0 && played++ >= options.trials_per_device) break;
      const Trial& trial = trials[i];
      events.push_back({start, dds::ToObjectsMessage(trial.objects, device, options.stamp_base + start)});
      for (const Frame& f : trial.frames) {
        const double at = start + f.t;
        events.push_back({at, dds::ToGazeMessage(f, device, options.stamp_base + at)});
        events.push_back({at, dds::ToHandsMessage(f, device, frame_index++, options.stamp_base + at)});
      }
      start += trial.frames.back().t + 1.0 / trial.frame_rate + options.pause_between_trials;
    }
  }
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.at < b.at; });
  return events;
}

std::vector<Event> ScheduleRecording(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the recording");
  std::vector<Event> events;
  std::string line;
  double first = -1.0;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    try {
      const auto j = nlohmann::json::parse(line);
      const std::string topic = j.at("topic").get<std::string>();
      const double received = j.at("received").get<double>();
      if (first < 0) first = received;
      const auto& sample = j.at("sample");
      if (topic == "hands")
        events.push_back({received - first, dds::HandsFromJson(sample)});
      else if (topic == "gaze")
        events.push_back({received - first, dds::GazeFromJson(sample)});
      else if (topic == "objects")
        events.push_back({received - first, dds::ObjectsFromJson(sample)});
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": " + e.what());
    }
  }
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.at < b.at; });
  return events;
}

}  // namespace gazecast::player
