#include "gazecast/core/reach_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gazecast {

bool OnsetConfig::operator==(const OnsetConfig& o) const {
  return ToJson(*this) == ToJson(o);
}

nlohmann::json ToJson(const OnsetConfig& c) {
  return {{"onset_speed", c.onset_speed},
          {"onset_frames", c.onset_frames},
          {"rest_speed", c.rest_speed},
          {"rest_frames", c.rest_frames},
          {"max_frames", c.max_frames},
          {"gap_reset_s", c.gap_reset_s},
          {"speed_smoothing", c.speed_smoothing},
          {"lookback_frames", c.lookback_frames},
          {"noise_speed", c.noise_speed},
          {"noise_frames", c.noise_frames},
          {"frame_rate", c.frame_rate}};
}

OnsetConfig OnsetConfigFromJson(const nlohmann::json& j) {
  OnsetConfig c;
  c.onset_speed = j.value("onset_speed", c.onset_speed);
  c.onset_frames = j.value("onset_frames", c.onset_frames);
  c.rest_speed = j.value("rest_speed", c.rest_speed);
  c.rest_frames = j.value("rest_frames", c.rest_frames);
  c.max_frames = j.value("max_frames", c.max_frames);
  c.gap_reset_s = j.value("gap_reset_s", c.gap_reset_s);
  c.speed_smoothing = j.value("speed_smoothing", c.speed_smoothing);
  c.lookback_frames = j.value("lookback_frames", c.lookback_frames);
  c.noise_speed = j.value("noise_speed", 0.0);  // a file without it was trained with fixed thresholds
  c.noise_frames = j.value("noise_frames", c.noise_frames);
  c.frame_rate = j.value("frame_rate", c.frame_rate);
  if (!(c.frame_rate > 0 && c.frame_rate <= 1000))
    throw std::invalid_argument("onset frame_rate must be in (0, 1000] Hz");
  return c;
}

int FramesAtRate(int frames, double from, double to) {
  return std::max(1, static_cast<int>(std::lround(frames * to / from)));
}

OnsetConfig AtFrameRate(const OnsetConfig& c, double rate) {
  if (SameFrameRate(c.frame_rate, rate)) return c;
  const auto frames = [&](int n) { return FramesAtRate(n, c.frame_rate, rate); };
  OnsetConfig out = c;
  out.onset_frames = frames(c.onset_frames);
  out.rest_frames = frames(c.rest_frames);
  out.max_frames = frames(c.max_frames);
  out.speed_smoothing = frames(c.speed_smoothing);
  out.lookback_frames = frames(c.lookback_frames);
  out.noise_frames = frames(c.noise_frames);
  out.frame_rate = rate;
  return out;
}

double ReachTracker::PalmSpeed(double* measured) const {
  *measured = -1;
  const int k = config_.speed_smoothing;
  if (static_cast<int>(history_.size()) < 2 * k) return 0.0;
  const double dt = (history_.back().t - history_.front().t) / (2 * k - 1);
  if (dt <= 0) return 0.0;
  double speed = 0.0;
  bool gap = false;  // a hand seen in the history but not in all of it: its speed is unknown
  for (Side side : {Side::kLeft, Side::kRight}) {
    Eigen::Vector3d older = Eigen::Vector3d::Zero(), newer = Eigen::Vector3d::Zero();
    int tracked = 0;
    for (int i = 0; i < 2 * k; ++i) {
      const Frame& f = history_[i];
      if (!f.Tracked(side)) continue;
      ++tracked;
      (i < k ? older : newer) += PalmPosition(f.joints, side);
    }
    if (tracked == 2 * k) {
      speed = std::max(speed, (newer - older).norm() / k / (k * dt));
      *measured = speed;
    } else if (tracked > 0) {
      gap = true;
    }
  }
  // While a hand is lost for a moment, the speed holds: a dropout neither starts nor ends a reach.
  return gap ? std::max(speed, last_speed_) : speed;
}

bool ReachTracker::NoiseMeasured() const {
  return config_.noise_speed <= 0 || 2 * static_cast<int>(rest_speeds_.size()) >= config_.noise_frames;
}

void ReachTracker::AddRestSpeed(double speed) {
  rest_speeds_.push_back(speed);
  if (static_cast<int>(rest_speeds_.size()) > config_.noise_frames) rest_speeds_.pop_front();
}

void ReachTracker::FollowNoise() {
  onset_threshold_ = config_.onset_speed;
  rest_threshold_ = config_.rest_speed;
  if (config_.noise_speed <= 0 || !NoiseMeasured()) return;
  median_scratch_.assign(rest_speeds_.begin(), rest_speeds_.end());
  const auto middle = median_scratch_.begin() + static_cast<long>(median_scratch_.size() / 2);
  std::nth_element(median_scratch_.begin(), middle, median_scratch_.end());
  // Each threshold over noise_speed is one factor, so that a rest_speed equal to noise_speed compares a
  // speed with the median itself: a frame at the median is then on the same side in any world frame.
  onset_threshold_ = std::max(config_.onset_speed, *middle * (config_.onset_speed / config_.noise_speed));
  rest_threshold_ = std::max(config_.rest_speed, *middle * (config_.rest_speed / config_.noise_speed));
}

void ReachTracker::Reset() {
  Restart();
  rest_speeds_.clear();
  onset_threshold_ = config_.onset_speed;
  rest_threshold_ = config_.rest_speed;
}

void ReachTracker::Restart() {
  EndReach();
  recent_.clear();
  recent_speeds_.clear();
  fast_speeds_.clear();
  history_.clear();
  last_speed_ = 0;
}

void ReachTracker::EndReach() {
  reaching_ = false;
  fast_run_ = still_run_ = 0;
  window_.clear();
}

ReachTracker::Change ReachTracker::Add(const Frame& frame) {
  const Frame* previous = reaching_ ? &window_.back() : (recent_.empty() ? nullptr : &recent_.back());
  Change ended = Change::kNone;
  if (previous && frame.t - previous->t > config_.gap_reset_s) {  // a pause: afresh, the noise kept
    ended = reaching_ ? Change::kEnded : Change::kNone;
    Restart();
  }
  history_.push_back(frame);
  if (static_cast<int>(history_.size()) > 2 * config_.speed_smoothing) history_.pop_front();
  double measured = -1;
  const double speed = PalmSpeed(&measured);
  last_speed_ = speed;

  Change change = Change::kContinued;
  if (!reaching_) {
    recent_.push_back(frame);
    recent_speeds_.push_back(speed);
    if (static_cast<int>(recent_.size()) > config_.lookback_frames)
      recent_.pop_front(), recent_speeds_.pop_front();
    // The noise is measured on frames outside a reach: a fast run's speeds count once it ends short of one.
    if (NoiseMeasured() && speed > onset_threshold_) {
      ++fast_run_;
      if (measured >= 0) fast_speeds_.push_back(measured);
    } else {
      fast_run_ = 0;
      for (double fast : fast_speeds_) AddRestSpeed(fast);
      fast_speeds_.clear();
      if (measured >= 0) AddRestSpeed(measured);
      FollowNoise();
    }
    if (fast_run_ < config_.onset_frames) return ended;
    fast_speeds_.clear();
    size_t start = recent_.size() - 1;  // walk back to the last frame that was still
    while (start > 0 && recent_speeds_[start - 1] >= rest_threshold_) --start;
    window_.assign(recent_.begin() + static_cast<long>(start), recent_.end());
    recent_.clear();
    recent_speeds_.clear();
    reaching_ = true;
    still_run_ = 0;
    change = Change::kStarted;
  } else {
    window_.push_back(frame);
  }
  still_run_ = speed < rest_threshold_ ? still_run_ + 1 : 0;
  if (still_run_ >= config_.rest_frames || static_cast<int>(window_.size()) > config_.max_frames) {
    EndReach();
    return Change::kEnded;
  }
  return change;
}

std::vector<ReachSpan> FindReaches(const std::vector<Frame>& frames, const OnsetConfig& config) {
  std::vector<ReachSpan> spans;
  ReachTracker tracker(config);
  for (int i = 0; i < static_cast<int>(frames.size()); ++i) {
    const bool was_reaching = tracker.Reaching();
    const int window_before = static_cast<int>(tracker.Window().size());
    switch (tracker.Add(frames[i])) {
      case ReachTracker::Change::kStarted:
        spans.push_back({i + 1 - static_cast<int>(tracker.Window().size()), i});
        break;
      case ReachTracker::Change::kContinued:
        spans.back().last = i;
        break;
      case ReachTracker::Change::kEnded:  // the frame that ended it is not part of it
        if (was_reaching && window_before > 0) spans.back().last = i - 1;
        break;
      case ReachTracker::Change::kNone:
        break;
    }
  }
  return spans;
}

int DetectedOnset(const Trial& trial, const OnsetConfig& config) {
  int onset = -1;
  for (const ReachSpan& s : FindReaches(trial.frames, AtFrameRate(config, trial.frame_rate))) {
    if (s.first > trial.contact_frame) break;
    onset = s.first;
    if (s.last >= trial.contact_frame) break;
  }
  return onset;
}

}  // namespace gazecast
