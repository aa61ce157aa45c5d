#include "server_config.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

namespace gazecast::server {
namespace {

using nlohmann::json;

class ConfigReader {
 public:
  ConfigReader(const json& doc, std::string origin) : doc_(doc), origin_(std::move(origin)) {}

  void Read(const char* key, std::string* out) {
    if (const json* v = Find(key)) {
      if (!v->is_string()) Fail(key, "a string");
      *out = v->get<std::string>();
    }
  }
  void Read(const char* key, int* out, int lo, int hi) {
    if (const json* v = Find(key)) {
      if (!v->is_number_integer() || v->get<long>() < lo || v->get<long>() > hi)
        Fail(key, "an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
      *out = v->get<int>();
    }
  }
  void Read(const char* key, double* out, double lo, double hi, bool lo_allowed = false) {
    if (const json* v = Find(key)) {
      const bool above_lo = v->is_number() && (lo_allowed ? v->get<double>() >= lo : v->get<double>() > lo);
      if (!above_lo || v->get<double>() > hi)
        Fail(key,
             "a number in " + std::string(lo_allowed ? "[" : "(") + Number(lo) + ", " + Number(hi) + "]");
      *out = v->get<double>();
    }
  }
  void Read(const char* key, std::vector<std::string>* out) {
    if (const json* v = Find(key)) {
      if (!v->is_array()) Fail(key, "a list of device id strings");
      out->clear();
      for (const auto& e : *v) {
        if (!e.is_string() || e.get<std::string>().empty())
          Fail(key, "a list of non-empty device id strings");
        out->push_back(e.get<std::string>());
      }
    }
  }
  void RejectUnknownKeys() const {
    for (const auto& [key, value] : doc_.items())
      if (!seen_.count(key)) throw std::invalid_argument(origin_ + ": unknown key \"" + key + "\"");
  }

 private:
  const json* Find(const char* key) {
    seen_.insert(key);
    auto it = doc_.find(key);
    return it == doc_.end() ? nullptr : &*it;
  }
  [[noreturn]] void Fail(const char* key, const std::string& allowed) const {
    throw std::invalid_argument(origin_ + ": \"" + key + "\" must be " + allowed + ", got " +
                                doc_[key].dump());
  }
  static std::string Number(double x) {
    std::ostringstream s;
    s << x;
    return s.str();
  }

  const json& doc_;
  std::string origin_;
  std::set<std::string> seen_;
};

}  // namespace

ServerConfig ParseServerConfig(const std::string& json_text, const std::string& origin) {
  json doc;
  try {
    doc = json::parse(json_text, nullptr, true, /*ignore_comments=*/true);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number that overflows
    throw std::invalid_argument(origin + ": not valid JSON: " + e.what());
  }
  if (!doc.is_object()) throw std::invalid_argument(origin + ": expected a JSON object");
  ServerConfig c;
  ConfigReader r(doc, origin);
  r.Read("server_id", &c.server_id);
  r.Read("domain_id", &c.domain_id, 0, 232);
  r.Read("qos_file", &c.qos_file);
  r.Read("model", &c.model);
  r.Read("frame_rate", &c.frame_rate, 0.0, 1000.0);
  // The frame counts a file leaves out cover the time the 30 Hz defaults do; those it gives are its frames.
  const auto at_rate = [&](int frames) {
    return FramesAtRate(frames, OnsetConfig{}.frame_rate, c.frame_rate);
  };
  c.onset = AtFrameRate(c.onset, c.frame_rate);
  c.min_input_frames = std::max(2, at_rate(c.min_input_frames));
  c.forecast_every_frames = at_rate(c.forecast_every_frames);
  r.Read("min_input_frames", &c.min_input_frames, 2, 1000);
  r.Read("max_input_frames", &c.onset.max_frames, 2, 10000);
  r.Read("forecast_every_frames", &c.forecast_every_frames, 1, 1000);
  r.Read("onset_speed", &c.onset.onset_speed, 0.0, 10.0);
  r.Read("onset_frames", &c.onset.onset_frames, 1, 100);
  r.Read("rest_speed", &c.onset.rest_speed, 0.0, 10.0);
  r.Read("rest_frames", &c.onset.rest_frames, 1, 1000);
  r.Read("noise_speed", &c.onset.noise_speed, 0.0, 10.0, /*lo_allowed=*/true);
  r.Read("noise_frames", &c.onset.noise_frames, 2, 1000);
  r.Read("stale_after_s", &c.stale_after_s, 0.0, 3600.0);
  r.Read("gap_reset_s", &c.onset.gap_reset_s, 0.0, 3600.0);
  r.Read("status_period_s", &c.status_period_s, 0.0, 3600.0);
  r.Read("peer_lease_s", &c.peer_lease_s, 0.0, 3600.0);
  r.Read("forecast_threads", &c.forecast_threads, 0, 256);
  r.Read("max_waiting_forecasts", &c.max_waiting_forecasts, 1, 1000000);
  r.Read("max_forecast_batch", &c.max_forecast_batch, 1, 1024);
  r.Read("max_queued_samples", &c.max_queued_samples, 1, 100000000);
  r.Read("max_devices", &c.max_devices, 1, 100000);
  r.Read("devices", &c.devices);
  r.Read("frame_id", &c.frame_id);
  r.Read("workspace_limit_m", &c.workspace_limit_m, 0.0, 1000.0);
  r.Read("max_time_jump_s", &c.max_time_jump_s, 0.0, 3600.0);
  r.Read("gaze_max_gap_s", &c.gaze_max_gap_s, 0.0, 10.0);
  r.Read("log_interval_s", &c.log_interval_s, 0.0, 3600.0);
  r.RejectUnknownKeys();
  if (c.server_id.empty()) throw std::invalid_argument(origin + ": \"server_id\" must not be empty");
  if (c.model.empty())
    throw std::invalid_argument(origin +
                                ": \"model\" must be \"default\", \"constant-velocity\" or a model file");
  if (c.onset.max_frames < c.min_input_frames)
    throw std::invalid_argument(origin + ": \"max_input_frames\" must be at least \"min_input_frames\"");
  if (c.onset.rest_speed >= c.onset.onset_speed)
    throw std::invalid_argument(origin + ": \"rest_speed\" must be below \"onset_speed\"");
  return c;
}

std::string DefaultServerId() {
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  return std::string("gazecast-server@") + host + ":" + std::to_string(getpid());
}

ServerConfig LoadServerConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open the server config");
  std::stringstream text;
  text << in.rdbuf();
  return ParseServerConfig(text.str(), path);
}

}  // namespace gazecast::server
