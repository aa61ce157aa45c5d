// Grasp types of the paper's Table I and the hand shapes and orientations that realise them.
#pragma once

#include "gazecast/core/rng.hpp"
#include "gazecast/data/synth/hand_model.hpp"

namespace gazecast::synth {

// Type A: cylindrical power grasp (bottle); B: flat hand (paper); C: wide pinch of an edge or a flat object
// (book, phone); D: precision pinch (pen, earphone).
enum class GraspType { kA, kB, kC, kD };

HandShape RestShape();

// The shape holding an object of `width` (m) between thumb and fingers.
HandShape GraspShape(GraspType type, double width, const HandBones& bones);

// The most open shape of the reach; maximum grip aperture grows with object width (about 0.8 w + 6 cm).
HandShape MaxApertureShape(double max_aperture, const HandBones& bones);

// Hand orientation at contact. `approach` is the horizontal direction from the hand's start to the object.
HandFrame GraspFrame(GraspType type, const Eigen::Vector3d& approach, Side side, Rng& rng);
HandFrame RestFrame(Side side, double inward_angle);

// The point of the hand that arrives at the object's grasp point, in world coordinates.
Eigen::Vector3d GraspCentre(GraspType type, const std::array<Eigen::Vector3d, kJointsPerHand>& joints);

}  // namespace gazecast::synth
