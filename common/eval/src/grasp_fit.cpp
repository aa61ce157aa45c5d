#include "gazecast/eval/grasp_fit.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <string>

namespace gazecast::eval {

namespace {

double Median(std::vector<double> v) {
  const auto middle = v.begin() + v.size() / 2;
  std::nth_element(v.begin(), middle, v.end());
  return *middle;
}

GraspOffset MedianOffset(const std::vector<GraspOffset>& offsets) {
  GraspOffset out;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> values;
    for (const GraspOffset& o : offsets) values.push_back(o(axis));
    out(axis) = Median(values);
  }
  return out;
}

void AddReachOffsets(const TestTrial& t, std::vector<ReachOffset>* out) {
  const Trial& trial = *t.trial;
  if (trial.contact_frame < t.onset || trial.contact_frame >= static_cast<int>(t.truth.size())) return;
  for (Side side : {Side::kLeft, Side::kRight}) {
    const SceneObject* target =
        UsesHand(trial.hands, side) ? trial.FindObject(trial.TargetOf(side)) : nullptr;
    if (!target || target->keypoints.empty()) continue;
    const Eigen::Vector3d centre = target->Centre();
    const Eigen::Vector3d rest = PalmPosition(t.truth[trial.contact_frame].joints, side);
    const GraspOffset offset =
        ReachAxes(PalmPosition(t.truth[t.onset].joints, side), centre, side).transpose() * (rest - centre);
    if (offset.allFinite())
      out->push_back({target->label, trial.subject, static_cast<int>(target->keypoints.size()), offset});
  }
}

}  // namespace

std::vector<ReachOffset> ReachOffsets(const std::vector<TestTrial>& trials) {
  std::vector<ReachOffset> out;
  for (const TestTrial& t : trials) AddReachOffsets(t, &out);
  return out;
}

std::vector<ReachOffset> ReachOffsets(const std::vector<Trial>& trials, const OnsetConfig& onset,
                                      int* with_reach) {
  std::vector<ReachOffset> out;
  int prepared = 0;
  for (const Trial& trial : trials)
    if (const std::optional<TestTrial> t = PrepareTestTrial(trial, onset))
      AddReachOffsets(*t, &out), ++prepared;
  if (with_reach) *with_reach = prepared;
  return out;
}

GraspOffsets FitGraspOffsets(const std::vector<ReachOffset>& reaches, const LeftOut& left_out,
                             int min_samples) {
  std::map<std::string, std::vector<GraspOffset>> by_label;
  std::map<int, std::vector<GraspOffset>> by_shape;
  std::vector<GraspOffset> all;
  for (const ReachOffset& r : reaches) {
    if ((!left_out.subject.empty() && r.subject == left_out.subject) ||
        (!left_out.label.empty() && r.label == left_out.label))
      continue;
    by_label[r.label].push_back(r.offset);
    by_shape[r.keypoints].push_back(r.offset);
    all.push_back(r.offset);
  }
  GraspOffsets out;
  const auto enough = [&](const std::vector<GraspOffset>& v) {
    return static_cast<int>(v.size()) >= min_samples;
  };
  for (const auto& [label, offsets] : by_label)
    if (enough(offsets)) out.by_label[label] = MedianOffset(offsets);
  for (const auto& [keypoints, offsets] : by_shape)
    if (enough(offsets)) out.by_shape[keypoints] = MedianOffset(offsets);
  if (enough(all)) out.overall = MedianOffset(all);
  return out;
}

GraspOffsets FitGraspOffsets(const std::vector<TestTrial>& trials, const LeftOut& left_out, int min_samples) {
  return FitGraspOffsets(ReachOffsets(trials), left_out, min_samples);
}

}  // namespace gazecast::eval
