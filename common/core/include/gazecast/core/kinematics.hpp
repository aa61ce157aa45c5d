// Measurements on a hand's trajectory within a trial: smoothed positions and speeds, motion onset.
#pragma once

#include <vector>

#include "gazecast/core/trial.hpp"

namespace gazecast {

// A joint's (or the palm's) position per frame, with untracked frames filled by linear interpolation
// between the nearest tracked ones, then smoothed by a centred moving average of `window` frames.
std::vector<Eigen::Vector3d> SmoothedTrack(const Trial& trial, Side side, int joint_index, int window = 5);
std::vector<Eigen::Vector3d> SmoothedPalmTrack(const Trial& trial, Side side, int window = 5);

// Speed per frame (m/s) by central differences.
std::vector<double> Speeds(const std::vector<Eigen::Vector3d>& track, double frame_rate);

// The frame at which the hand starts the movement whose speed peaks at `peak_frame`: walking back from the
// peak, the first frame after the last one below `rest_speed`.
int MotionOnsetFrame(const std::vector<double>& speeds, int peak_frame, double rest_speed = 0.08);

// The centred, offline estimate of the frame at which a trial's reaching hand (the right one of a two-handed
// trial) starts moving: MotionOnsetFrame of its smoothed palm speed, peaking before contact. It sees frames
// after the onset, so the causal tracker finds the same reach a few frames later.
int OfflineOnset(const Trial& trial);

// The object nearest the newest valid gaze point of `frames`, or null (no valid gaze, no objects).
const SceneObject* GazedObject(const std::vector<Frame>& frames, const std::vector<SceneObject>& objects);

// The hand that reaches for `target`: the one whose palm moved more over the frames (if either moved more
// than 2 cm), else the one nearer the target at the last frame. `frames` hold untracked hands' last poses.
Side ReachingHand(const std::vector<Frame>& frames, const Eigen::Vector3d& target);

// Index of the largest value in [begin, end).
int ArgMax(const std::vector<double>& values, int begin, int end);

}  // namespace gazecast
