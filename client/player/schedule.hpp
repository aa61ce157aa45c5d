// What the player will publish and when: every device's samples on one time line.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "gazecast/core/trial.hpp"
#include "gazecast/dds/convert.hpp"

namespace gazecast::player {

using Message =
    std::variant<gazecast_msgs::msg::Hands, gazecast_msgs::msg::Gaze, gazecast_msgs::msg::Objects>;

struct Event {
  double at = 0.0;  // s after playback starts, in stream time
  Message message;
};

struct ScheduleOptions {
  int devices = 1;
  std::string device_prefix = "glasses-";
  double stamp_base = 0.0;            // stamps are stamp_base + stream time
  double pause_between_trials = 0.5;  // s of silence, which the server reads as the end of a reach
  int trials_per_device = 0;          // 0: all
  // Device i starts i / devices of this many seconds late: 0 has every device's camera tick at the same
  // instant (the worst case for a server); a frame period spreads the ticks evenly, as independent clocks do.
  double start_spread_s = 0.0;
};

// Device i plays trials i, i + devices, i + 2 devices, ...; each trial's scene is published at its start.
std::vector<Event> ScheduleTrials(const std::vector<Trial>& trials, const ScheduleOptions& options);

// A logger recording (JSON lines) replayed with its original timing and stamps; only sensor topics.
std::vector<Event> ScheduleRecording(const std::string& path);

std::string DeviceName(const ScheduleOptions& options, int index);

}  // namespace gazecast::player
