// Trials turned into the arrays training and evaluation draw from (see sequence.hpp for the rules).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "gazecast/core/trial.hpp"
#include "gazecast/model/sequence.hpp"

namespace gazecast::train {

struct PreparedTrial {
  std::string subject, motion;
  model::FrameArrays frames;  // held over untracked hands and invalid gaze, world frame
  Eigen::MatrixXd objects;    // (m × 12) key points
  int onset = 0;              // detected motion onset
  int contact = 0;
};

std::vector<PreparedTrial> PrepareTrials(const std::vector<Trial>& trials);

// A generator training sequence: codes s_1..s_T of the frames [start, start + 4T), the code holding the
// contact frame last, and their gaze (T × 12, world frame).
struct CodeSequenceFrames {
  int start = 0, codes = 0;
  Eigen::MatrixXd poses, gaze;  // (4T × 126), (4T × 3)
};
CodeSequenceFrames SequenceFrames(const PreparedTrial& trial, int start);

}  // namespace gazecast::train
