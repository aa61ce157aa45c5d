#include "gazecast/data/aria/hand_landmarks.hpp"

namespace gazecast::aria {

MediaPipeJoints MediaPipeFromAria(const AriaLandmarks& aria) {
  MediaPipeJoints joints;
  for (int m = 0; m < kJointsPerHand; ++m) {
    const int a = kMediaPipeFromAria[m];
    if (a >= 0) joints[m] = aria[a];
  }
  joints[joint::kThumbCmc] =
      aria[kAriaWrist] + kThumbCmcFractionFromWrist * (aria[kAriaThumbIntermediate] - aria[kAriaWrist]);
  return joints;
}

}  // namespace gazecast::aria
