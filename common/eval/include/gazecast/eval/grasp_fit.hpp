// The grasp offsets (core/grasp_offsets.hpp) read from trials: for each reaching hand, where its palm is at
// the contact frame relative to its target's centre, in the frame of the reach from its palm at the detected
// onset. Each offset is the per-axis median of its objects' (robust to the odd trial), kept for labels and
// shapes with at least `min_samples` reaches, and for all of them.
#pragma once

#include <string>
#include <tuple>
#include <vector>

#include "gazecast/core/grasp_offsets.hpp"
#include "gazecast/eval/metrics.hpp"

namespace gazecast::eval {

// The reaches a fit leaves out: those of a label, as if its objects had not been seen, and those of a
// subject, as if that person had not been seen (empty: none).
struct LeftOut {
  std::string label, subject;
  bool operator<(const LeftOut& o) const { return std::tie(label, subject) < std::tie(o.label, o.subject); }
};

// One reaching hand's grasp offset and what a fit groups and leaves it out by.
struct ReachOffset {
  std::string label, subject;
  int keypoints = 0;  // its target's: the shape
  GraspOffset offset;
};
std::vector<ReachOffset> ReachOffsets(const std::vector<TestTrial>& trials);
// The same from trials not yet prepared, one trial's held frames at a time; `with_reach` (may be null)
// counts the trials with a detected reach.
std::vector<ReachOffset> ReachOffsets(const std::vector<Trial>& trials, const OnsetConfig& onset,
                                      int* with_reach = nullptr);

GraspOffsets FitGraspOffsets(const std::vector<ReachOffset>& reaches, const LeftOut& left_out = {},
                             int min_samples = 8);
GraspOffsets FitGraspOffsets(const std::vector<TestTrial>& trials, const LeftOut& left_out = {},
                             int min_samples = 8);

}  // namespace gazecast::eval
