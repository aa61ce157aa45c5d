#include "device_session.hpp"

#include <algorithm>
#include <cmath>

#include "gazecast/core/held_frames.hpp"

namespace gazecast::server {
namespace {

constexpr int kBackwardsBeforeClockReset = 30;
constexpr size_t kSpeedSmoothing = 3;  // frames in the causal speed average
constexpr size_t kPreOnsetFrames = 12;

StampCheck CheckStamp(double t, double max_jump, double* last, int* backwards_run) {
  if (t <= *last) {
    if (++*backwards_run < kBackwardsBeforeClockReset) return StampCheck::kBackwards;
    *backwards_run = 0;
    *last = t;
    return StampCheck::kJumpRestart;
  }
  *backwards_run = 0;
  const bool jump = *last > -1e299 && t - *last > max_jump;
  *last = t;
  return jump ? StampCheck::kJumpRestart : StampCheck::kAccept;
}

}  // namespace

StampCheck DeviceSession::CheckHandsStamp(double t) {
  const StampCheck check = CheckStamp(t, config_.max_time_jump_s, &last_hands_t_, &backwards_hands_);
  if (check == StampCheck::kJumpRestart) {
    ++clock_jumps;
    EndReach();
    recent_.clear();
    recent_speeds_.clear();
    raw_speeds_.clear();
  }
  return check;
}

StampCheck DeviceSession::CheckGazeStamp(double t) {
  const StampCheck check = CheckStamp(t, config_.max_time_jump_s, &last_gaze_t_, &backwards_gaze_);
  if (check == StampCheck::kJumpRestart) gaze_.clear();
  return check;
}

double DeviceSession::PalmSpeed(const Frame& previous, const Frame& current) const {
  const double dt = current.t - previous.t;
  if (dt <= 0) return 0.0;
  double speed = 0.0;
  for (Side side : {Side::kLeft, Side::kRight})
    if (previous.Tracked(side) && current.Tracked(side))
      speed = std::max(
          speed, (PalmPosition(current.joints, side) - PalmPosition(previous.joints, side)).norm() / dt);
  return speed;
}

bool DeviceSession::AddHands(const Frame& frame, double received_at) {
  newest_received_at_ = received_at;
  last_received_ = received_at;
  const Frame* previous = reaching_ ? (window_.empty() ? nullptr : &window_.back())
                                    : (recent_.empty() ? nullptr : &recent_.back());
  if (previous && frame.t - previous->t > config_.gap_reset_s) {  // a pause in the stream: start afresh
    EndReach();
    recent_.clear();
    recent_speeds_.clear();
    raw_speeds_.clear();
    previous = nullptr;
  }
  if (previous) raw_speeds_.push_back(PalmSpeed(*previous, frame));
  if (raw_speeds_.size() > kSpeedSmoothing) raw_speeds_.pop_front();
  double speed = 0.0;
  for (double s : raw_speeds_) speed += s;
  if (!raw_speeds_.empty()) speed /= static_cast<double>(raw_speeds_.size());

  if (!reaching_) {
    recent_.push_back(frame);
    recent_speeds_.push_back(speed);
    if (recent_.size() > kPreOnsetFrames) recent_.pop_front(), recent_speeds_.pop_front();
    fast_run_ = speed > config_.onset_speed ? fast_run_ + 1 : 0;
    if (fast_run_ < config_.onset_frames) return false;
    // Onset: walk back to the last frame that was still, as the trainer's onset finder does.
    size_t start = recent_.size() - 1;
    while (start > 0 && recent_speeds_[start - 1] >= config_.rest_speed) --start;
    window_.assign(recent_.begin() + static_cast<long>(start), recent_.end());
    recent_.clear();
    recent_speeds_.clear();
    reaching_ = true;
    still_run_ = 0;
    ++reaches_;
  } else {
    window_.push_back(frame);
  }
  still_run_ = speed < config_.rest_speed ? still_run_ + 1 : 0;
  if (still_run_ >= config_.rest_frames || WindowFrames() > config_.max_input_frames) {
    EndReach();
    return false;
  }
  const int n = WindowFrames();
  return n >= config_.min_input_frames && (n - config_.min_input_frames) % config_.forecast_every_frames == 0;
}

void DeviceSession::EndReach() {
  reaching_ = false;
  fast_run_ = still_run_ = 0;
  window_.clear();
}

void DeviceSession::CheckStale(double now) {
  if (reaching_ && Stale(now)) EndReach();
}

void DeviceSession::AddGaze(const GazeSample& sample) {
  gaze_.push_back(sample);
  // Keep what a window can need: its length plus the alignment tolerance.
  const double keep = config_.max_input_frames / config_.frame_rate + 2 * config_.gaze_max_gap_s + 1.0;
  while (!gaze_.empty() && gaze_.front().t < sample.t - keep) gaze_.pop_front();
}

PredictorInput DeviceSession::BuildInput() const {
  PredictorInput input;
  input.frame_rate = config_.frame_rate;
  input.objects = objects_;
  for (const Frame& source : window_) {
    Frame f = source;
    // Gaze at the frame's time: interpolated between the samples around it, or the nearest within the gap.
    auto after = std::lower_bound(gaze_.begin(), gaze_.end(), f.t,
                                  [](const GazeSample& g, double t) { return g.t < t; });
    const GazeSample* best = nullptr;
    if (after != gaze_.end() && after != gaze_.begin() && after->valid && std::prev(after)->valid &&
        after->t - std::prev(after)->t <= 2 * config_.gaze_max_gap_s) {
      const GazeSample &a = *std::prev(after), &b = *after;
      const double w = b.t > a.t ? (f.t - a.t) / (b.t - a.t) : 0.0;
      f.gaze = (1 - w) * a.point + w * b.point;
      f.gaze_valid = true;
    } else {
      for (auto it : {after, after == gaze_.begin() ? gaze_.end() : std::prev(after)})
        if (it != gaze_.end() && it->valid && std::abs(it->t - f.t) <= config_.gaze_max_gap_s &&
            (!best || std::abs(it->t - f.t) < std::abs(best->t - f.t)))
          best = &*it;
      f.gaze_valid = best != nullptr;
      f.gaze = best ? best->point : Eigen::Vector3d::Zero();
    }
    input.frames.push_back(f);
  }
  HoldLastTracked(&input.frames);
  return input;
}

}  // namespace gazecast::server
