// What the visualiser knows of every device, fed by the DDS callbacks (any thread). A forecast that is
// due for rendering becomes a VizSnapshot queued for the render loop.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "gazecast_msgs/msg/Forecast.h"
#include "gazecast_msgs/msg/Gaze.h"
#include "gazecast_msgs/msg/Hands.h"
#include "gazecast_msgs/msg/Objects.h"
#include "viz_snapshot.hpp"

namespace gazecast::viz {

struct SceneStateOptions {
  int render_every = 1;        // render every Nth forecast of a device
  double trail_seconds = 1.5;  // observed palm history shown
  size_t max_pending = 256;    // snapshots waiting for the renderer; beyond this new ones are dropped
};

struct SceneCounters {
  uint64_t hands = 0, gaze = 0, objects = 0, forecasts = 0;
  uint64_t rejected = 0;        // objects messages that FromObjectsMessage refused, bad forecasts
  uint64_t render_dropped = 0;  // due snapshots dropped because the renderer fell behind
};

class SceneState {
 public:
  explicit SceneState(const SceneStateOptions& options);

  void OnHands(const gazecast_msgs::msg::Hands& message);
  void OnGaze(const gazecast_msgs::msg::Gaze& message);
  void OnObjects(const gazecast_msgs::msg::Objects& message);
  void OnForecast(const gazecast_msgs::msg::Forecast& message);

  // Waits up to `timeout` for snapshots to render and takes them all, oldest first.
  std::vector<VizSnapshot> TakePending(std::chrono::milliseconds timeout);

  bool AnyForecast() const;
  // Seconds since the last forecast arrived (0 before the first).
  double SecondsSinceLastForecast() const;
  SceneCounters Counters() const;

 private:
  struct PalmSample {
    double stamp;
    Eigen::Vector3d palm[2];
    bool tracked[2];
  };
  struct GazeSample {
    double stamp;
    Eigen::Vector3d point;
    bool valid;
  };
  struct Device {
    std::vector<SceneObject> objects;
    std::deque<PalmSample> palms;  // stamp order
    std::deque<GazeSample> gaze;
    int forecasts = 0;
  };

  VizSnapshot Snapshot(const Device& device, const std::string& device_id, ForecastView forecast) const;
  double HistorySeconds() const;

  SceneStateOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable pending_ready_;
  std::map<std::string, Device> devices_;
  std::vector<VizSnapshot> pending_;
  SceneCounters counters_;
  std::chrono::steady_clock::time_point last_forecast_at_;
};

// The wire forecast as the renderer's view of it; throws std::invalid_argument on non-finite values.
ForecastView FromForecastMessage(const gazecast_msgs::msg::Forecast& message);

}  // namespace gazecast::viz
