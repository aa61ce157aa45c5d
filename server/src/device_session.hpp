// Everything the server keeps for one device: its recent gaze, its scene, and the reach in progress,
// found in the live hand stream by motion onset and ended by stillness after contact, staleness or length.
#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "forecast_workers.hpp"
#include "gazecast/core/reach_tracker.hpp"
#include "gazecast/predict/predictor.hpp"
#include "server_config.hpp"

namespace gazecast::server {

struct TopicCounters {
  uint64_t accepted = 0;
  uint64_t rejected = 0;
};

struct GazeSample {
  double t = 0.0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  bool valid = false;
};

enum class StampCheck { kAccept, kBackwards, kJumpRestart };

// What the forecast workers count for a device while the ingest thread owns its session.
struct ForecastCounters {
  std::atomic<uint64_t> due{0}, published{0}, out_of_distribution{0}, superseded{0}, dropped{0}, failed{0};
  std::atomic<double> last_lag{0.0};  // s from the newest input's arrival to its forecast's publication
};

class DeviceSession {
 public:
  // `memory`: what the device's forecasts leave for the next (Predictor::NewMemory), or none.
  DeviceSession(std::string device_id, const ServerConfig& config,
                std::shared_ptr<ForecastMemory> memory = nullptr)
      : memory(std::move(memory)),
        id_(std::move(device_id)),
        config_(config),
        tracker_(AtFrameRate(config.onset, config.frame_rate)) {}

  // Time checks before a sample is accepted: backwards samples are rejected (until so many arrive in a row
  // that the device's clock must have been reset), a forward jump restarts the reach.
  StampCheck CheckHandsStamp(double t);
  StampCheck CheckGazeStamp(double t);

  // An accepted hand frame (t = its stamp). Returns true when a forecast is due.
  bool AddHands(const Frame& frame, double received_at);
  void AddGaze(const GazeSample& sample);
  void SetObjects(std::vector<SceneObject> objects) { objects_ = std::move(objects); }

  // The frames since onset, untracked hands holding their last tracked pose, gaze aligned to frame times.
  PredictorInput BuildInput() const;
  void BuildInputInto(PredictorInput* input) const;  // in the storage `input` has
  // The due forecast's job, written over `job` (ForecastWorkers::Spare): this device, its input and stamps,
  // its counters and memory.
  void BuildJobInto(ForecastJob* job) const;
  // Ends the reach when the device has been silent for stale_after_s.
  void CheckStale(double now);

  bool Reaching() const { return tracker_.Reaching(); }
  bool Stale(double now) const { return last_received_ > 0 && now - last_received_ > config_.stale_after_s; }
  int WindowFrames() const { return static_cast<int>(tracker_.Window().size()); }
  double NewestStamp() const { return tracker_.Window().empty() ? 0.0 : tracker_.Window().back().t; }
  double NewestReceivedAt() const { return newest_received_at_; }
  const std::string& Id() const { return id_; }
  uint64_t Reaches() const { return reaches_; }

  TopicCounters hands, gaze, objects;
  const std::shared_ptr<ForecastCounters> counters = std::make_shared<ForecastCounters>();
  const std::shared_ptr<ForecastMemory> memory;  // used only by the worker computing its forecast
  uint64_t clock_jumps = 0;

 private:
  std::string id_;
  const ServerConfig& config_;
  ReachTracker tracker_;
  std::deque<GazeSample> gaze_;
  std::vector<SceneObject> objects_;
  double last_hands_t_ = -1e300, last_gaze_t_ = -1e300;
  int backwards_hands_ = 0, backwards_gaze_ = 0;
  double newest_received_at_ = 0.0, last_received_ = 0.0;
  uint64_t reaches_ = 0;
};

}  // namespace gazecast::server
