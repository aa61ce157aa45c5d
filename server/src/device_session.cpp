#include "device_session.hpp"

#include <algorithm>
#include <cmath>

#include "gazecast/core/held_frames.hpp"

namespace gazecast::server {
namespace {

constexpr int kBackwardsBeforeClockReset = 30;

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
    tracker_.Reset();
  }
  return check;
}

StampCheck DeviceSession::CheckGazeStamp(double t) {
  const StampCheck check = CheckStamp(t, config_.max_time_jump_s, &last_gaze_t_, &backwards_gaze_);
  if (check == StampCheck::kJumpRestart) gaze_.clear();
  return check;
}

bool DeviceSession::AddHands(const Frame& frame, double received_at) {
  newest_received_at_ = received_at;
  last_received_ = received_at;
  const ReachTracker::Change change = tracker_.Add(frame);
  if (change == ReachTracker::Change::kStarted) ++reaches_;
  if (change != ReachTracker::Change::kStarted && change != ReachTracker::Change::kContinued) return false;
  const int n = WindowFrames();
  return n >= config_.min_input_frames && (n - config_.min_input_frames) % config_.forecast_every_frames == 0;
}

void DeviceSession::CheckStale(double now) {
  if (tracker_.Reaching() && Stale(now)) tracker_.Reset();
}

void DeviceSession::AddGaze(const GazeSample& sample) {
  gaze_.push_back(sample);
  // Keep what a window can need: its length plus the alignment tolerance.
  const double keep = config_.onset.max_frames / config_.onset.frame_rate + 2 * config_.gaze_max_gap_s + 1.0;
  while (!gaze_.empty() && gaze_.front().t < sample.t - keep) gaze_.pop_front();
}

PredictorInput DeviceSession::BuildInput() const {
  PredictorInput input;
  BuildInputInto(&input);
  return input;
}

void DeviceSession::BuildJobInto(ForecastJob* job) const {
  job->device = id_;
  BuildInputInto(&job->input);
  job->newest_stamp = NewestStamp();
  job->received_at = NewestReceivedAt();
  job->counters = counters;
  job->memory = memory;
}

void DeviceSession::BuildInputInto(PredictorInput* out) const {
  PredictorInput& input = *out;
  input.frame_rate = config_.frame_rate;
  input.objects = objects_;  // assigned over the old, in its storage
  input.frames.clear();
  input.frames.reserve(tracker_.Window().size());
  for (const Frame& source : tracker_.Window()) {
    Frame f = source;
    // Gaze at the frame's time: the sample at that time, else interpolated between valid samples around it,
    // else the nearest sample within the gap (which may say the gaze was invalid, a blink).
    auto after = std::lower_bound(gaze_.begin(), gaze_.end(), f.t,
                                  [](const GazeSample& g, double t) { return g.t < t; });
    const GazeSample* next = after != gaze_.end() ? &*after : nullptr;
    const GazeSample* previous = after != gaze_.begin() ? &*std::prev(after) : nullptr;
    f.gaze_valid = false;
    f.gaze = Eigen::Vector3d::Zero();
    if (next && next->t == f.t) {
      f.gaze_valid = next->valid, f.gaze = next->point;
    } else if (next && previous && next->valid && previous->valid &&
               next->t - previous->t <= 2 * config_.gaze_max_gap_s) {
      const double w = (f.t - previous->t) / (next->t - previous->t);
      f.gaze = (1 - w) * previous->point + w * next->point;
      f.gaze_valid = true;
    } else {
      const GazeSample* nearest = !previous || (next && next->t - f.t < f.t - previous->t) ? next : previous;
      if (nearest && std::abs(nearest->t - f.t) <= config_.gaze_max_gap_s)
        f.gaze_valid = nearest->valid, f.gaze = nearest->point;
    }
    if (!f.gaze_valid) f.gaze.setZero();
    input.frames.push_back(f);
  }
  HoldLastTracked(&input.frames);
}

}  // namespace gazecast::server
