// Aria's 21 hand landmarks and their mapping onto the 21 MediaPipe joints of the trial format.
//
// Aria order (projectaria_tools mps::HandLandmark), then the MediaPipe joint each one becomes:
//   0 thumb fingertip     -> 4 THUMB_TIP         11 middle proximal      -> 9  MIDDLE_MCP
//   1 index fingertip     -> 8 INDEX_TIP         12 middle intermediate  -> 10 MIDDLE_PIP
//   2 middle fingertip    -> 12 MIDDLE_TIP       13 middle distal        -> 11 MIDDLE_DIP
//   3 ring fingertip      -> 16 RING_TIP         14 ring proximal        -> 13 RING_MCP
//   4 pinky fingertip     -> 20 PINKY_TIP        15 ring intermediate    -> 14 RING_PIP
//   5 wrist               -> 0 WRIST             16 ring distal          -> 15 RING_DIP
//   6 thumb intermediate  -> 2 THUMB_MCP         17 pinky proximal       -> 17 PINKY_MCP
//   7 thumb distal        -> 3 THUMB_IP          18 pinky intermediate   -> 18 PINKY_PIP
//   8 index proximal      -> 5 INDEX_MCP         19 pinky distal         -> 19 PINKY_DIP
//   9 index intermediate  -> 6 INDEX_PIP         20 palm centre          -> (not used)
//  10 index distal        -> 7 INDEX_DIP
// Aria has no thumb CMC joint; MediaPipe joint 1 is estimated on the wrist -> thumb MCP segment.
#pragma once

#include <Eigen/Core>
#include <array>

#include "gazecast/core/trial.hpp"

namespace gazecast::aria {

constexpr int kAriaLandmarkCount = 21;
constexpr int kAriaWrist = 5;
constexpr int kAriaThumbIntermediate = 6;
constexpr int kAriaPalmCentre = 20;

// kMediaPipeFromAria[m] is the Aria landmark that becomes MediaPipe joint m; -1 for the estimated thumb CMC.
constexpr std::array<int, kJointsPerHand> kMediaPipeFromAria = {5,  -1, 6,  7,  0,  8, 9,  10, 1,  11, 12,
                                                                13, 2,  14, 15, 16, 3, 17, 18, 19, 4};

// Where the thumb CMC sits on the wrist -> thumb MCP segment, as a fraction from the wrist. The thumb
// metacarpal (CMC -> MCP) is about 0.25 of hand length (Buchholz et al. 1992), ~4.6 cm of the ~8 cm that
// Aria's wrist -> thumb MCP distance measures on the sample recordings, which puts the CMC ~0.4 of the way
// out.
constexpr double kThumbCmcFractionFromWrist = 0.4;

using AriaLandmarks = std::array<Eigen::Vector3d, kAriaLandmarkCount>;
using MediaPipeJoints = std::array<Eigen::Vector3d, kJointsPerHand>;

MediaPipeJoints MediaPipeFromAria(const AriaLandmarks& aria);

}  // namespace gazecast::aria
