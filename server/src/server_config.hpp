// The prediction server's settings: a JSON file (docs/service.md), every key optional, every value checked.
#pragma once

#include <string>
#include <vector>

namespace gazecast::server {

struct ServerConfig {
  std::string server_id = "gazecast-server";
  int domain_id = 0;
  std::string qos_file;                  // empty: FASTRTPS_DEFAULT_PROFILES_FILE or config/gazecast_qos.xml
  std::string model = "default";  // "default" (the shipped model), "constant-velocity" or a model file
  double frame_rate = 30.0;              // Hz of the hand stream
  int min_input_frames = 8;              // frames since onset before the first forecast
  int max_input_frames = 90;             // the window keeps at most this many frames since onset
  int forecast_every_frames = 2;         // forecast period, in input frames
  double onset_speed = 0.12;             // m/s: palm speed that starts a reach
  int onset_frames = 2;                  // consecutive frames above onset_speed
  double rest_speed = 0.05;              // m/s: below this the hand counts as still
  int rest_frames = 8;                   // still this long after moving: the reach is over
  double stale_after_s = 1.0;            // no input this long: the device is stale and its reach ends
  double gap_reset_s = 0.25;             // hand frames further apart than this end the reach (no speed across)
  double status_period_s = 1.0;
  int max_devices = 64;
  std::vector<std::string> devices;      // if not empty, only these device ids are accepted
  std::string frame_id = "world";        // the only frame id accepted
  double workspace_limit_m = 3.0;        // a coordinate beyond this is rejected
  double max_time_jump_s = 2.0;          // a forward jump beyond this restarts the device's window
  double gaze_max_gap_s = 0.1;           // gaze further than this from a hand frame does not count for it
  double log_interval_s = 2.0;           // rejection log lines per reason at most this often
};

// Throws std::invalid_argument naming the key and what is allowed.
ServerConfig ParseServerConfig(const std::string& json_text, const std::string& origin);
ServerConfig LoadServerConfig(const std::string& path);

}  // namespace gazecast::server
