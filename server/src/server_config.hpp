// The prediction server's settings: a JSON file (docs/service.md), every key optional, every value checked.
#pragma once

#include <string>
#include <vector>

#include "gazecast/core/reach_tracker.hpp"

namespace gazecast::server {

// "gazecast-server@<host>:<pid>".
std::string DefaultServerId();

struct ServerConfig {
  std::string server_id = DefaultServerId();  // unique per process: several servers may share a domain
  int domain_id = 0;
  std::string qos_file;           // empty: FASTRTPS_DEFAULT_PROFILES_FILE or config/gazecast_qos.xml
  std::string model = "default";  // "default" (the shipped model), "constant-velocity" or a model file
  double frame_rate = 30.0;       // Hz of the hand stream
  // In frames of the stream; a config file that leaves them out gets these 30 Hz ones scaled to frame_rate.
  int min_input_frames = 8;       // frames since onset before the first forecast
  int forecast_every_frames = 2;  // forecast period, in input frames
  // The reach tracker (core/reach_tracker.hpp), the one training used: keys onset_speed, onset_frames,
  // rest_speed, rest_frames, gap_reset_s and max_input_frames (its max_frames). Its frame counts are at
  // onset.frame_rate (a config file's at its frame_rate); a session's tracker takes them at frame_rate.
  OnsetConfig onset;
  double stale_after_s = 1.0;        // no input this long: the device is stale and its reach ends
  double status_period_s = 0.25;     // also the heartbeat other servers count this one live by
  double peer_lease_s = 1.0;         // a server whose status has not come for this long is gone
  int forecast_threads = 0;          // workers computing forecasts; 0: one per core
  int max_waiting_forecasts = 1024;  // in all; beyond, the oldest waiting forecast is dropped
  int max_forecast_batch = 16;       // forecasts a worker computes together, at most
  int max_queued_samples = 200000;   // received, not yet processed; beyond, new samples are dropped
  int max_devices = 64;
  std::vector<std::string> devices;  // if not empty, only these device ids are accepted
  std::string frame_id = "world";    // the only frame id accepted
  double workspace_limit_m = 3.0;    // a coordinate beyond this is rejected
  double max_time_jump_s = 2.0;      // a forward jump beyond this restarts the device's window
  double gaze_max_gap_s = 0.1;       // gaze further than this from a hand frame does not count for it
  double log_interval_s = 2.0;       // rejection log lines per reason at most this often
};

// Throws std::invalid_argument naming the key and what is allowed.
ServerConfig ParseServerConfig(const std::string& json_text, const std::string& origin);
ServerConfig LoadServerConfig(const std::string& path);

}  // namespace gazecast::server
