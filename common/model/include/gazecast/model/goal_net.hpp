// The goal network: where the reaching hand's palm will be at contact, relative to the gazed object's
// centre, and how long until then, from what the input shows of that hand and that object. The gaze reach
// sends the palm to the object's centre; a palm at contact sits 7–13 cm from it (the fingers wrap the
// object), so this is the physics prior's correction that the served forecast blends in. A multilayer
// perceptron: features → Linear → ReLU → Linear → ReLU → Linear → (offset xyz / kGoalScale, log seconds).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "gazecast/core/trial.hpp"
#include "gazecast/model/features.hpp"
#include "gazecast/model/layers.hpp"
#include "gazecast/model/linear.hpp"

namespace gazecast::model {

constexpr int kGoalFeatureDims = 41;
constexpr int kGoalOutputDims = 4;
constexpr double kGoalScale = 0.1;  // m: positions enter and leave the network in units of 10 cm

// The network's view of one input: the reaching hand (mirrored to look like a right hand when it is the
// left, so one mapping serves both) and the gazed object, in the window's canonical frame.
struct GoalQuery {
  Side hand = Side::kRight;
  Eigen::Vector3d centre;  // the gazed object's centre, canonical
  Eigen::Matrix<double, kGoalFeatureDims, 1> features;
};
// `frames` of the window (at least 4) were observed; `object` is the gazed object, as canonical key points.
// `object_keypoints`: one row of CanonicalWindow::objects.
using KeypointRow = Eigen::Ref<const Eigen::RowVectorXd, 0, Eigen::InnerStride<>>;
GoalQuery MakeGoalQuery(const CanonicalWindow& w, int frames, Side hand, const KeypointRow& object_keypoints,
                        double frame_rate);

// The query for an input window (held frames; `w` its canonical window): the gazed object and the hand
// that reaches for it; none without valid gaze or objects. `object` (may be null) gets the object's index.
std::optional<GoalQuery> QueryFor(const std::vector<Frame>& frames, const std::vector<SceneObject>& objects,
                                  const CanonicalWindow& w, double frame_rate, int* object = nullptr);

struct Goal {
  Eigen::Vector3d palm;  // canonical
  double seconds = 0;    // from the window's last observed frame to contact
};
// The network's output mapped back: un-scaled, un-mirrored, placed at the object.
Goal GoalFromOutput(const GoalQuery& q, const Eigen::Matrix<double, 1, kGoalOutputDims>& y);
// The training target for a query whose palm ends at `palm` (canonical) after `seconds`.
Eigen::Matrix<double, 1, kGoalOutputDims> GoalTarget(const GoalQuery& q, const Eigen::Vector3d& palm,
                                                     double seconds);

template <class S>
class GoalNet {
 public:
  GoalNet(int hidden, uint64_t seed);
  GoalNet(const GoalNet&) = delete;
  GoalNet& operator=(const GoalNet&) = delete;

  Mat<S> Forward(const Mat<S>& x);  // (batch × kGoalFeatureDims) → (batch × kGoalOutputDims)
  void Backward(const Mat<S>& dy);
  Mat<S> Apply(const Mat<S>& x) const;
  void ApplyInto(const Mat<S>& x, Mat<S>* y) const;  // Apply, into `y`

  int hidden() const { return hidden_; }
  ParamArena<S>& arena() { return arena_; }
  const ParamArena<S>& arena() const { return arena_; }

 private:
  int hidden_;
  ParamArena<S> arena_;
  Linear<S> in_, mid_, out_;
  Relu<S> relu_in_, relu_mid_;
};

}  // namespace gazecast::model
