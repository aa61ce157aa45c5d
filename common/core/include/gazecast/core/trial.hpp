// A grasp trial: the one in-memory form that the synthesiser, the Aria importer, the trainer, the
// evaluator and the sensor player share. Frames, units and joint order are those of DESIGN.md.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace gazecast {

constexpr int kJointsPerHand = 21;
constexpr int kHandDims = kJointsPerHand * 3;  // 63
constexpr int kPoseDims = 2 * kHandDims;       // 126: left hand, then right hand
constexpr int kMaxObjects = 8;
constexpr int kMaxKeypoints = 4;

enum class Side { kLeft = 0, kRight = 1 };

// MediaPipe joint indices used across the code base.
namespace joint {
constexpr int kWrist = 0;
constexpr int kThumbCmc = 1;
constexpr int kThumbTip = 4;
constexpr int kIndexMcp = 5;
constexpr int kIndexTip = 8;
constexpr int kMiddleMcp = 9;
constexpr int kRingMcp = 13;
constexpr int kPinkyMcp = 17;
constexpr int kPinkyTip = 20;
}  // namespace joint

using Pose = Eigen::Matrix<double, kPoseDims, 1>;

struct Frame {
  double t = 0.0;  // seconds since the trial's first frame
  Pose joints = Pose::Zero();
  bool tracked[2] = {false, false};  // indexed by Side
  Eigen::Vector3d gaze = Eigen::Vector3d::Zero();
  bool gaze_valid = false;

  Eigen::Vector3d Joint(Side side, int j) const {
    return joints.segment<3>(static_cast<int>(side) * kHandDims + 3 * j);
  }
  void SetJoint(Side side, int j, const Eigen::Vector3d& p) {
    joints.segment<3>(static_cast<int>(side) * kHandDims + 3 * j) = p;
  }
  bool Tracked(Side side) const { return tracked[static_cast<int>(side)]; }
};

struct SceneObject {
  int id = 0;
  std::string label;
  std::vector<Eigen::Vector3d> keypoints;  // 1 to kMaxKeypoints points

  Eigen::Vector3d Centre() const;
  // Distance from p to the object's shape: a point, the segment between two key points, or the polygon of
  // three or four (a flat object's outline).
  double DistanceTo(const Eigen::Vector3d& p) const;
};

// Which hands take part in the trial's motion.
enum class HandsUsed { kLeft, kRight, kBoth };

struct Trial {
  std::string subject;
  std::string motion;  // one of kMotions
  HandsUsed hands = HandsUsed::kRight;
  double frame_rate = 30.0;
  std::string source;  // "synthetic", "aria", "logger", ...
  std::vector<SceneObject> objects;
  std::vector<int> target_ids;  // ids into objects; two for bimanual motions
  int contact_frame = 0;        // index of the frame at which the hand(s) reach the target(s)
  std::vector<Frame> frames;

  const SceneObject* FindObject(int id) const;
  // The id of the object `side` reaches for (targets list the left hand's first in bimanual motions).
  int TargetOf(Side side) const;
};

// The 7 motions of the paper's Table I, by their names in the trial format.
inline const std::vector<std::string> kMotions = {
    "pick_bottle", "move_paper", "pick_book", "pick_phone", "pick_pen", "pick_earphones", "write_on_paper"};

// Palm position as DESIGN.md defines it: mean of the wrist and the four finger MCP joints.
Eigen::Vector3d PalmPosition(const Pose& pose, Side side);
// DESIGN.md's position error between two poses: the palm distance, averaged over both hands (m).
double PalmError(const Pose& a, const Pose& b);

const char* ToString(HandsUsed hands);
bool ParseHandsUsed(const std::string& text, HandsUsed* hands);
bool UsesHand(HandsUsed hands, Side side);

bool SameFrameRate(double a, double b);  // within 1 % (29.97 Hz is 30 Hz)

}  // namespace gazecast
