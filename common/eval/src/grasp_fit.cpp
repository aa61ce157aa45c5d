#include "gazecast/eval/grasp_fit.hpp"

#include <algorithm>
#include <map>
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

}  // namespace

GraspOffsets FitGraspOffsets(const std::vector<TestTrial>& trials, const LeftOut& left_out, int min_samples) {
  std::map<std::string, std::vector<GraspOffset>> by_label;
  std::map<int, std::vector<GraspOffset>> by_shape;
  std::vector<GraspOffset> all;
  for (const TestTrial& t : trials) {
    const Trial& trial = *t.trial;
    if (trial.contact_frame < t.onset || trial.contact_frame >= static_cast<int>(t.truth.size()) ||
        (!left_out.subject.empty() && trial.subject == left_out.subject))
      continue;
    for (Side side : {Side::kLeft, Side::kRight}) {
      const SceneObject* target =
          UsesHand(trial.hands, side) ? trial.FindObject(trial.TargetOf(side)) : nullptr;
      if (!target || target->keypoints.empty() ||
          (!left_out.label.empty() && target->label == left_out.label))
        continue;
      const Eigen::Vector3d centre = target->Centre();
      const Eigen::Vector3d rest = PalmPosition(t.truth[trial.contact_frame].joints, side);
      const GraspOffset offset =
          ReachAxes(PalmPosition(t.truth[t.onset].joints, side), centre, side).transpose() * (rest - centre);
      if (!offset.allFinite()) continue;
      by_label[target->label].push_back(offset);
      by_shape[static_cast<int>(target->keypoints.size())].push_back(offset);
      all.push_back(offset);
    }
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

}  // namespace gazecast::eval
