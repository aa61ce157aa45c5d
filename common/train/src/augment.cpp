#include "gazecast/train/augment.hpp"

#include <algorithm>
#include <cmath>

namespace gazecast::train {
namespace {

constexpr double kHandSizeRange = 0.15;
constexpr double kTimeWarpRange = 0.25;
constexpr double kGazeOffsetDegMin = 1.0, kGazeOffsetDegMax = 3.0, kGazeJitterDeg = 0.3;
constexpr double kGazeLatencyMaxS = 0.15;
constexpr double kBlinksPerSecond = 0.3;
constexpr double kLongGazeLossChance = 0.1;
constexpr double kHandLossStartChance = 0.01, kLongHandLossChance = 0.1;
constexpr double kObjectNoiseM = 0.01, kKeypointNoiseM = 0.005, kJointNoiseM = 0.001;
constexpr double kEyeHeightM = 0.45;  // above the hands' start: where gaze angles are measured from

Eigen::Vector3d RandomUnit(Rng& rng) {
  Eigen::Vector3d v(rng.Normal(), rng.Normal(), rng.Normal());
  return v.norm() > 1e-12 ? v.normalized() : Eigen::Vector3d::UnitX();
}

// Marks runs of frames as lost: a run of min..max frames starts at a frame with chance `start_chance`.
template <typename Lose>
void LoseRuns(int frames, double start_chance, int min_run, int max_run, Rng& rng, Lose lose) {
  for (int i = 0; i < frames; ++i) {
    if (!rng.Chance(start_chance)) continue;
    const int run = rng.Int(min_run, max_run);
    for (int k = i; k < std::min(frames, i + run); ++k) lose(k);
    i += run;
  }
}

void GazeNoise(Trial* trial, Rng& rng) {
  if (trial->frames.empty()) return;
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();
  for (Side side : {Side::kLeft, Side::kRight}) eye += 0.5 * trial->frames.front().Joint(side, joint::kWrist);
  eye.z() += kEyeHeightM;
  const double offset_rad = rng.Uniform(kGazeOffsetDegMin, kGazeOffsetDegMax) * M_PI / 180.0;
  const Eigen::Vector3d offset_direction = RandomUnit(rng);
  const double jitter_rad = kGazeJitterDeg * M_PI / 180.0;
  for (Frame& f : trial->frames) {
    if (!f.gaze_valid) continue;
    const double distance = (f.gaze - eye).norm();
    f.gaze += distance * (std::tan(offset_rad) * offset_direction +
                          Eigen::Vector3d(rng.Normal(0, jitter_rad), rng.Normal(0, jitter_rad),
                                          rng.Normal(0, jitter_rad)));
  }
}

void GazeLatency(Trial* trial, Rng& rng) {
  const int delay = static_cast<int>(std::lround(rng.Uniform(0.0, kGazeLatencyMaxS) * trial->frame_rate));
  for (int i = static_cast<int>(trial->frames.size()) - 1; i >= 0; --i) {
    const Frame& from = trial->frames[std::max(0, i - delay)];
    trial->frames[i].gaze = from.gaze;
    trial->frames[i].gaze_valid = from.gaze_valid;
  }
}

void GazeDropout(Trial* trial, Rng& rng) {
  const int n = static_cast<int>(trial->frames.size());
  auto lose = [trial](int k) {
    trial->frames[k].gaze_valid = false;
    trial->frames[k].gaze.setZero();
  };
  LoseRuns(n, kBlinksPerSecond / trial->frame_rate, 3, 5, rng, lose);
  if (n > 20 && rng.Chance(kLongGazeLossChance)) {
    const int run = rng.Int(10, 20), start = rng.Int(0, n - run);
    for (int k = start; k < start + run; ++k) lose(k);
  }
}

void TrackingDropout(Trial* trial, Rng& rng) {
  const int n = static_cast<int>(trial->frames.size());
  for (int s = 0; s < 2; ++s) {
    auto lose = [trial, s](int k) {
      trial->frames[k].tracked[s] = false;
      trial->frames[k].joints.segment<kHandDims>(s * kHandDims).setZero();
    };
    LoseRuns(n, kHandLossStartChance, 1, 4, rng, lose);
    if (n > 20 && rng.Chance(kLongHandLossChance)) {
      const int run = rng.Int(5, 12), start = rng.Int(0, n - run);
      for (int k = start; k < start + run; ++k) lose(k);
    }
  }
}

void KeypointNoise(Trial* trial, Rng& rng) {
  for (SceneObject& o : trial->objects) {
    const Eigen::Vector3d shift(rng.Normal(0, kObjectNoiseM), rng.Normal(0, kObjectNoiseM), 0.0);
    for (Eigen::Vector3d& p : o.keypoints)
      p += shift + Eigen::Vector3d(rng.Normal(0, kKeypointNoiseM), rng.Normal(0, kKeypointNoiseM), 0.0);
  }
  for (Frame& f : trial->frames)
    for (int s = 0; s < 2; ++s)
      if (f.tracked[s])
        for (int d = 0; d < kHandDims; ++d) f.joints(s * kHandDims + d) += rng.Normal(0, kJointNoiseM);
}

}  // namespace

void AugmentOptions::SetAll(bool on) {
  hand_size = time_warp = mirror = gaze_noise = gaze_latency = gaze_dropout = tracking_dropout =
      keypoint_noise = on;
}

bool AugmentOptions::Any() const {
  return hand_size || time_warp || mirror || gaze_noise || gaze_latency || gaze_dropout || tracking_dropout ||
         keypoint_noise;
}

nlohmann::json ToJson(const AugmentOptions& o) {
  return {{"hand_size", o.hand_size},
          {"time_warp", o.time_warp},
          {"mirror", o.mirror},
          {"gaze_noise", o.gaze_noise},
          {"gaze_latency", o.gaze_latency},
          {"gaze_dropout", o.gaze_dropout},
          {"tracking_dropout", o.tracking_dropout},
          {"keypoint_noise", o.keypoint_noise}};
}

void ScaleHands(Trial* trial, double left_scale, double right_scale) {
  const double scale[2] = {left_scale, right_scale};
  for (Frame& f : trial->frames)
    for (Side side : {Side::kLeft, Side::kRight}) {
      if (!f.Tracked(side)) continue;
      const double k = scale[static_cast<int>(side)];
      const Eigen::Vector3d wrist = f.Joint(side, joint::kWrist);
      for (int j = 1; j < kJointsPerHand; ++j) f.SetJoint(side, j, wrist + k * (f.Joint(side, j) - wrist));
    }
}

Trial TimeWarp(const Trial& trial, double speed) {
  Trial out = trial;
  const int n = static_cast<int>(trial.frames.size());
  const int frames = std::max(2, static_cast<int>(std::floor((n - 1) / speed)) + 1);
  out.frames.assign(frames, Frame{});
  for (int i = 0; i < frames; ++i) {
    const double source = std::min(i * speed, static_cast<double>(n - 1));
    const int a = static_cast<int>(std::floor(source)), b = std::min(a + 1, n - 1);
    const double w = source - a;
    const Frame &fa = trial.frames[a], &fb = trial.frames[b];
    const Frame& nearest = w < 0.5 ? fa : fb;
    Frame& f = out.frames[i];
    f.t = i / trial.frame_rate;
    for (int s = 0; s < 2; ++s) {
      const int o = s * kHandDims;
      if (fa.tracked[s] && fb.tracked[s]) {
        f.joints.segment<kHandDims>(o) =
            (1 - w) * fa.joints.segment<kHandDims>(o) + w * fb.joints.segment<kHandDims>(o);
        f.tracked[s] = true;
      } else {
        f.joints.segment<kHandDims>(o) = nearest.joints.segment<kHandDims>(o);
        f.tracked[s] = nearest.tracked[s];
      }
    }
    if (fa.gaze_valid && fb.gaze_valid) {
      f.gaze = (1 - w) * fa.gaze + w * fb.gaze;
      f.gaze_valid = true;
    } else {
      f.gaze = nearest.gaze;
      f.gaze_valid = nearest.gaze_valid;
    }
  }
  out.contact_frame = std::clamp(static_cast<int>(std::lround(trial.contact_frame / speed)), 0, frames - 1);
  return out;
}

void Mirror(Trial* trial) {
  auto flip = [](Eigen::Vector3d* p) { p->x() = -p->x(); };
  for (SceneObject& o : trial->objects)
    for (Eigen::Vector3d& p : o.keypoints) flip(&p);
  for (Frame& f : trial->frames) {
    const Eigen::Matrix<double, kHandDims, 1> left = f.joints.head<kHandDims>();
    f.joints.head<kHandDims>() = f.joints.tail<kHandDims>();
    f.joints.tail<kHandDims>() = left;
    std::swap(f.tracked[0], f.tracked[1]);
    for (int j = 0; j < 2 * kJointsPerHand; ++j) f.joints(3 * j) = -f.joints(3 * j);
    flip(&f.gaze);
  }
  if (trial->hands == HandsUsed::kLeft)
    trial->hands = HandsUsed::kRight;
  else if (trial->hands == HandsUsed::kRight)
    trial->hands = HandsUsed::kLeft;
  else
    std::reverse(trial->target_ids.begin(), trial->target_ids.end());  // listed left hand first
}

Trial Augment(const Trial& trial, const AugmentOptions& o, Rng& rng) {
  Trial out = o.time_warp ? TimeWarp(trial, rng.Uniform(1 - kTimeWarpRange, 1 + kTimeWarpRange)) : trial;
  if (o.hand_size) {
    const double scale = rng.Uniform(1 - kHandSizeRange, 1 + kHandSizeRange);  // one person, both hands alike
    ScaleHands(&out, scale, scale);
  }
  if (o.mirror && rng.Chance(0.5)) Mirror(&out);
  if (o.keypoint_noise) KeypointNoise(&out, rng);
  if (o.gaze_latency) GazeLatency(&out, rng);
  if (o.gaze_noise) GazeNoise(&out, rng);
  if (o.gaze_dropout) GazeDropout(&out, rng);
  if (o.tracking_dropout) TrackingDropout(&out, rng);
  return out;
}

}  // namespace gazecast::train
