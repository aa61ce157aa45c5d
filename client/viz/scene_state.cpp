#include "scene_state.hpp"

#include <stdexcept>

#include "gazecast/dds/convert.hpp"

namespace gazecast::viz {
namespace {

// Samples stamped this far before the newest one mean the source started over (a replay loop, a restart).
constexpr double kRestartJumpSeconds = 0.5;
// A trail starts over after a gap this long, or where a palm moved this far in one frame (a new trial, a
// tracker swap): a line across such a jump would draw a motion that never happened.
constexpr double kTrailGapSeconds = 0.25;
constexpr double kTrailJumpMetres = 0.1;
// Gaze older than this at the forecast's stamp is not shown as the current fixation.
constexpr double kGazeMaxAgeSeconds = 0.5;
// Stamps within this of the forecast's count as "at" it (the server copies the newest input's stamp).
constexpr double kStampTolerance = 1e-3;

template <class Sample>
void Append(std::deque<Sample>& history, const Sample& sample, double keep_seconds) {
  if (!history.empty() && sample.stamp < history.back().stamp - kRestartJumpSeconds) history.clear();
  history.push_back(sample);
  while (history.front().stamp < sample.stamp - keep_seconds) history.pop_front();
}

}  // namespace

ForecastView FromForecastMessage(const gazecast_msgs::msg::Forecast& message) {
  ForecastView view;
  view.stamp = dds::FromStamp(message.header().stamp());
  view.frame_period = message.frame_period();
  view.input_frames = message.input_frames();
  view.model_id = message.model_id();
  view.variant = message.variant();
  Forecast& f = view.forecast;
  for (const auto& pose : message.frames()) f.frames.push_back(dds::FromHandPose(pose));
  f.end_pose = dds::FromHandPose(message.end_pose());
  f.moving_hand = message.moving_hand() == 0 ? Side::kLeft : Side::kRight;
  f.target_object_id = message.target_object_id();
  f.target_probability = message.target_probability();
  f.time_to_contact = message.time_to_contact();
  for (const Pose& p : f.frames)
    if (!p.allFinite()) throw std::invalid_argument("forecast frame is not finite");
  if (!f.end_pose.allFinite()) throw std::invalid_argument("forecast end pose is not finite");
  return view;
}

SceneState::SceneState(const SceneStateOptions& options) : options_(options) {
  if (options_.render_every < 1) throw std::invalid_argument("render_every must be at least 1");
}

double SceneState::HistorySeconds() const {
  return options_.trail_seconds + 2.0;
}

void SceneState::OnHands(const gazecast_msgs::msg::Hands& message) {
  const Frame frame = dds::FromHandsMessage(message);
  PalmSample sample{frame.t, {}, {}};
  for (Side side : {Side::kLeft, Side::kRight}) {
    const int s = static_cast<int>(side);
    sample.palm[s] = PalmPosition(frame.joints, side);
    sample.tracked[s] = frame.Tracked(side) && sample.palm[s].allFinite();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  ++counters_.hands;
  Append(devices_[message.device_id()].palms, sample, HistorySeconds());
}

void SceneState::OnGaze(const gazecast_msgs::msg::Gaze& message) {
  const auto& f = message.fixation();
  const GazeSample sample{dds::FromStamp(message.header().stamp()), Eigen::Vector3d(f[0], f[1], f[2]),
                          message.valid()};
  std::lock_guard<std::mutex> lock(mutex_);
  ++counters_.gaze;
  Append(devices_[message.device_id()].gaze, sample, HistorySeconds());
}

void SceneState::OnObjects(const gazecast_msgs::msg::Objects& message) {
  std::vector<SceneObject> objects;
  try {
    objects = dds::FromObjectsMessage(message);
  } catch (const std::invalid_argument&) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++counters_.rejected;
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  ++counters_.objects;
  devices_[message.device_id()].objects = std::move(objects);
}

void SceneState::OnForecast(const gazecast_msgs::msg::Forecast& message) {
  ForecastView view;
  try {
    view = FromForecastMessage(message);
  } catch (const std::invalid_argument&) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++counters_.rejected;
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  ++counters_.forecasts;
  last_forecast_at_ = std::chrono::steady_clock::now();
  Device& device = devices_[message.device_id()];
  ++device.forecasts;
  if ((device.forecasts - 1) % options_.render_every != 0) return;
  if (pending_.size() >= options_.max_pending) {
    ++counters_.render_dropped;
    return;
  }
  pending_.push_back(Snapshot(device, message.device_id(), std::move(view)));
  pending_ready_.notify_one();
}

VizSnapshot SceneState::Snapshot(const Device& device, const std::string& device_id,
                                 ForecastView forecast) const {
  VizSnapshot snapshot;
  snapshot.device_id = device_id;
  snapshot.forecast_number = device.forecasts;
  snapshot.objects = device.objects;
  const double at = forecast.stamp + kStampTolerance;
  double previous_stamp = -1e300;
  for (const PalmSample& sample : device.palms) {
    if (sample.stamp > at) break;
    if (sample.stamp < forecast.stamp - options_.trail_seconds) continue;
    const bool gap = sample.stamp - previous_stamp > kTrailGapSeconds;
    previous_stamp = sample.stamp;
    for (int s = 0; s < 2; ++s) {
      auto& trail = snapshot.palm_trails[s];
      if (gap) trail.clear();
      if (!sample.tracked[s]) continue;
      if (!trail.empty() && (sample.palm[s] - trail.back()).norm() > kTrailJumpMetres) trail.clear();
      trail.push_back(sample.palm[s]);
    }
  }
  for (auto it = device.gaze.rbegin(); it != device.gaze.rend(); ++it) {
    if (it->stamp > at) continue;
    if (it->stamp < forecast.stamp - kGazeMaxAgeSeconds) break;
    if (it->valid && it->point.allFinite()) {
      snapshot.gaze_valid = true;
      snapshot.gaze = it->point;
      break;
    }
  }
  snapshot.forecast = std::move(forecast);
  return snapshot;
}

std::vector<VizSnapshot> SceneState::TakePending(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  pending_ready_.wait_for(lock, timeout, [this] { return !pending_.empty(); });
  std::vector<VizSnapshot> taken;
  taken.swap(pending_);
  return taken;
}

bool SceneState::AnyForecast() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counters_.forecasts > 0;
}

double SceneState::SecondsSinceLastForecast() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (counters_.forecasts == 0) return 0.0;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - last_forecast_at_).count();
}

SceneCounters SceneState::Counters() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counters_;
}

}  // namespace gazecast::viz
