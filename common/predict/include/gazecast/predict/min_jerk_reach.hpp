// The gaze baseline: the hand reaches, by a minimum-jerk profile, for the object nearest the current gaze
// point. The moving hand is the one that moved over the input (palm path over 2 cm), else the one nearer
// that object; it is translated rigidly (its shape kept) so that its palm goes from where it is, with the
// velocity it has, to the object's centre (or, given grasp offsets, to where a palm rests on it), and arrives
// at rest (a quintic with zero end velocity and
// acceleration). Its start velocity is the palm's mean over the last 4 frames, or, for the served forecast's
// reaches, the newest frame's (StartVelocity). The reach lasts 1.875·distance / peak_speed (the peak speed of
// a minimum-jerk reach from rest), at least min_duration; with `observed_timing` it lasts the time
// ObservedTimeLeft (reach_timing.hpp) reads from the input where it can. The other hand holds. No gaze point
// or no objects: every joint holds.
#pragma once

#include <array>
#include <utility>
#include <vector>

#include "gazecast/core/grasp_offsets.hpp"
#include "gazecast/predict/predictor.hpp"

namespace gazecast {

// How a reach reads its start velocity from the input: the mean over the last 4 frames (the rule as the
// baseline defines it; it lags an accelerating hand by 2 frames), or the derivative at the newest frame of a
// quadratic fitted by least squares to the last 6 (the served forecast's reaches). The fit needs at least 4
// frames, the hand tracked in each; else the mean is taken.
enum class StartVelocity { kMeanOfLastFrames, kFittedAtNewest };

// One hand's reach: its palm goes to `palm_goal` in `duration` seconds.
struct ReachGoal {
  Side hand = Side::kRight;
  Eigen::Vector3d palm_goal = Eigen::Vector3d::Zero();
  double duration = 1.0;  // s
};

// The goals of one forecast's reaches, at most one per hand, held without the heap.
class ReachGoals {
 public:
  static constexpr size_t kCapacity = 2;  // one per hand

  ReachGoals() = default;
  explicit ReachGoals(const ReachGoal& goal) { Add(goal); }
  void Add(const ReachGoal& goal);  // throws std::invalid_argument if the hand has one already

  const ReachGoal* begin() const { return goals_.data(); }
  const ReachGoal* end() const { return goals_.data() + count_; }
  size_t size() const { return count_; }
  const ReachGoal& operator[](size_t i) const { return goals_[i]; }

 private:
  std::array<ReachGoal, kCapacity> goals_{};
  size_t count_ = 0;
};

// The palm's velocity (m/s) at the newest of `held` (not empty), read as `start` says; zero with one frame.
Eigen::Vector3d StartPalmVelocity(const std::vector<Frame>& held, double frame_rate, Side hand,
                                  StartVelocity start);

// The frames after the last of `held` (frames whose untracked hands hold their last pose) in which each
// goal's hand is translated rigidly along a quintic from its palm, with its start velocity, to its goal,
// arriving at rest; hands without a goal hold. Frames run to the longest reach's end, at most `horizon`; a
// hand that has arrived holds.
std::vector<Pose> MinJerkReaches(const std::vector<Frame>& held, double frame_rate, const ReachGoals& goals,
                                 int horizon, StartVelocity start = StartVelocity::kMeanOfLastFrames);
// The same frames, into `frames` (what it held is replaced; its capacity is kept).
void MinJerkReachesInto(const std::vector<Frame>& held, double frame_rate, const ReachGoals& goals,
                        int horizon, StartVelocity start, std::vector<Pose>* frames);
// The forecast of those reaches, into `out` (its frames' capacity kept): it ends at their last frame, after
// as many frames, and names the object nearest its end (ChooseTarget).
void MinJerkForecastInto(const std::vector<Frame>& held, double frame_rate, const ReachGoals& goals,
                         int horizon, StartVelocity start, Side moving_hand,
                         const std::vector<SceneObject>& objects, Forecast* out);

class MinJerkReachPredictor : public Predictor {
 public:
  explicit MinJerkReachPredictor(int horizon_frames = 60, double peak_speed = 0.85, double min_duration = 0.3,
                                 bool observed_timing = false, GraspOffsets grasp = {},
                                 StartVelocity start = StartVelocity::kMeanOfLastFrames)
      : horizon_(horizon_frames),
        peak_speed_(peak_speed),
        min_duration_(min_duration),
        observed_timing_(observed_timing),
        grasp_(std::move(grasp)),
        start_(start) {}

  Forecast Predict(const PredictorInput& input) const override;
  // Predict, given the input's frames held (HeldLastTracked): a caller of several rules holds them once.
  Forecast PredictHeld(const PredictorInput& input, const std::vector<Frame>& held) const;
  // PredictHeld into `out`, whose frames' capacity is kept.
  void PredictHeldInto(const PredictorInput& input, const std::vector<Frame>& held, Forecast* out) const;
  std::string ModelId() const override { return "min-jerk-reach"; }
  std::string Variant() const override { return "baseline"; }
  int MaxHorizonFrames() const override { return horizon_; }
  const GraspOffsets& Grasp() const { return grasp_; }

 private:
  int horizon_;
  double peak_speed_;    // m/s
  double min_duration_;  // s
  bool observed_timing_;
  GraspOffsets grasp_;
  StartVelocity start_;
};

}  // namespace gazecast
