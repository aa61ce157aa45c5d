// The one causal motion-onset detector, used live by the server and offline by training and evaluation so
// that both cut the same windows. Frames arrive one at a time; the palm speed at a frame is, for each hand
// tracked over the last 2k frames (k = `speed_smoothing`), the distance between its mean palm position over
// the last k frames and over the k before, divided by the time between them; the larger of the two hands
// counts. (Averaging positions before differencing keeps tracker jitter of a few millimetres a frame well
// below the thresholds; frame-to-frame speeds of such jitter reach 0.1 m/s.) While a hand is lost for a
// moment the speed holds its last value, so that a dropout neither starts nor ends a reach. A reach starts
// once that speed stays above `onset_speed` for `onset_frames` frames; its first frame is found by walking
// back (over at most `lookback_frames`) to the last frame that was still (speed below `rest_speed`). It ends
// when the hand has been still for `rest_frames` frames, when it is longer than `max_frames`, or at a pause
// in the stream (frames more than `gap_reset_s` apart). A tracker that jitters more than the thresholds
// allow would start a reach at rest and never end it, so both thresholds follow its noise: they are
// multiplied by the median speed of the last `noise_frames` frames outside a reach over `noise_speed`,
// when that median is higher. The speeds measured are those of the hands seen throughout the speed's 2k
// frames (none held), outside a reach and outside the fast run that starts one; a pause in the stream keeps
// them, Reset does not. No reach starts before half of those frames have been seen: the noise is not known
// yet. The thresholds stay as they are during a reach, so a tracker that gets noisier within a reach (an
// occluded hand near the object) can keep it going until `max_frames`.
#pragma once

#include <algorithm>
#include <deque>
#include <nlohmann/json.hpp>
#include <vector>

#include "gazecast/core/trial.hpp"

namespace gazecast {

struct OnsetConfig {
  double onset_speed = 0.12;  // m/s
  int onset_frames = 2;
  double rest_speed = 0.05;  // m/s
  int rest_frames = 8;
  int max_frames = 90;
  double gap_reset_s = 0.25;
  int speed_smoothing = 3;
  int lookback_frames = 12;
  double noise_speed = 0.045;  // m/s; 0 keeps the thresholds fixed
  int noise_frames = 15;
  double frame_rate = 30;  // Hz: the rate the frame counts above are at

  bool operator==(const OnsetConfig& o) const;
};
nlohmann::json ToJson(const OnsetConfig& c);
OnsetConfig OnsetConfigFromJson(const nlohmann::json& j);  // missing keys keep their defaults
// `frames` at `from` Hz as frames at `to` Hz covering the same time, at least one.
int FramesAtRate(int frames, double from, double to);
// The same settings for frames at `rate`: each frame count covers the same time (FramesAtRate).
OnsetConfig AtFrameRate(const OnsetConfig& c, double rate);

class ReachTracker {
 public:
  explicit ReachTracker(const OnsetConfig& config = {})
      : config_(config), onset_threshold_(config.onset_speed), rest_threshold_(config.rest_speed) {
    median_scratch_.reserve(static_cast<size_t>(std::max(0, config.noise_frames)));
  }

  enum class Change { kNone, kStarted, kContinued, kEnded };
  // Takes the next frame (its t later than the previous one's).
  Change Add(const Frame& frame);
  void Reset();  // everything, the noise measured too (a new stream)

  bool Reaching() const { return reaching_; }
  // The speeds that start a reach and count as still now: the config's unless the noise has raised them.
  double OnsetThreshold() const { return onset_threshold_; }
  double RestThreshold() const { return rest_threshold_; }
  // The frames of the reach in progress, its first frame first; empty when not reaching.
  const std::deque<Frame>& Window() const { return window_; }

 private:
  // `measured`: the speed of the hands seen in every frame, not held; negative when there is none.
  double PalmSpeed(double* measured) const;
  void EndReach();
  void Restart();  // Reset but the noise kept
  void AddRestSpeed(double speed);
  bool NoiseMeasured() const;  // enough rest frames seen to start a reach
  void FollowNoise();          // sets the thresholds from the rest frames' speeds so far

  OnsetConfig config_;
  std::deque<Frame> recent_;          // the last frames before an onset, to find where the reach began
  std::deque<double> recent_speeds_;  // smoothed palm speed of each frame in recent_
  std::deque<Frame> window_;
  std::deque<Frame> history_;       // the last 2k frames, for the speed
  std::deque<double> rest_speeds_;  // the last `noise_frames` measured speeds outside a reach
  std::deque<double> fast_speeds_;  // of the fast run in progress: rest speeds if it ends short of a reach
  std::vector<double> median_scratch_;
  double onset_threshold_, rest_threshold_;
  double last_speed_ = 0;
  bool reaching_ = false;
  int fast_run_ = 0, still_run_ = 0;
};

// The reaches the tracker finds in a frame sequence: [first, last] frame indices, in order. A reach still
// going at the last frame ends there.
struct ReachSpan {
  int first = 0, last = 0;
};
std::vector<ReachSpan> FindReaches(const std::vector<Frame>& frames, const OnsetConfig& config);

// The first frame of the reach a trial's contact belongs to: the span holding the contact frame, else the
// last one that began before it; -1 when the tracker finds no reach before contact (the server would not
// forecast). `config` is taken at the trial's frame rate.
int DetectedOnset(const Trial& trial, const OnsetConfig& config);

}  // namespace gazecast
