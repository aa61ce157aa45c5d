// How trial frames become model inputs.
// - Frames whose hand is untracked hold that hand's last tracked values (the first tracked ones before any);
//   invalid gaze holds the last valid point the same way.
// - A training sequence starts `lead` frames or fewer before the detected motion onset (the palm-speed rule
//   of gazecast::MotionOnsetFrame on the moving hand(s), which is what the live server detects) and ends
//   with the code that holds the contact frame; frames before the trial's first are the first frame held.
// - Every 4 frames are one code; an input of n frames uses its newest 4·⌊n/4⌋.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "gazecast/core/trial.hpp"

namespace gazecast::model {

struct FrameArrays {
  Eigen::MatrixXd poses;  // (n × 126)
  Eigen::MatrixXd gaze;   // (n × 3)
};

FrameArrays PrepareFrames(const std::vector<Frame>& frames);

// The frame at which the trial's first moving hand sets off (detected as the server would).
int DetectedOnsetFrame(const Trial& trial);

// Rows [begin, begin + count) of a, with rows before 0 or past the end holding the nearest row.
Eigen::MatrixXd RowsHeld(const Eigen::MatrixXd& a, int begin, int count);

// The gaze of each code's frames as its token's gaze feature: normalised gaze (4T × 3) → (T × 12), the four
// points of code t in its row t.
Eigen::MatrixXf GazeFeatures(const Eigen::MatrixXf& gaze);

// Object key points (m × 12): up to 4 points, the last repeated to fill, in the world frame.
Eigen::MatrixXd ObjectKeypoints(const std::vector<SceneObject>& objects);

}  // namespace gazecast::model
