// How an input window becomes what the networks see: the one tokeniser of training, evaluation and the
// server.
// - Untracked hands hold their last tracked pose and invalid gaze the last valid point (HoldLastTracked);
//   flags say, per frame, which hands were tracked and whether gaze was valid. A hand, or gaze, never
//   observed in the window is zero in the canonical frame.
// - Every point is in the window's CanonicalFrame (origin and heading from its first frame and the
//   objects), so no world origin or axis direction reaches the networks.
// - Joints and points are z-scored by the model's Normalizer; flags enter as 0 or 1.
// - Codes are aligned to the window's first frame: code i covers frames 4i .. 4i + 3.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "gazecast/core/canonical_frame.hpp"
#include "gazecast/core/trial.hpp"
#include "gazecast/model/arena.hpp"
#include "gazecast/model/config.hpp"
#include "gazecast/model/scratch.hpp"

namespace gazecast::model {

// The first Frames() rows of poses, gaze, tracked and gaze_valid are the window's n frames. A window made
// into a used one keeps any rows beyond them, for the next window made into it.
struct CanonicalWindow {
  CanonicalFrame frame;
  Eigen::MatrixXd poses;       // (≥ n × 126)
  Eigen::MatrixXd gaze;        // (≥ n × 3)
  Eigen::MatrixXd tracked;     // (≥ n × 2), 1 where the hand was tracked
  Eigen::VectorXd gaze_valid;  // (≥ n), 1 where gaze was valid
  Eigen::MatrixXd objects;     // (m × 12): up to 4 key points, the last repeated to fill
  int length = 0;              // n; set by MakeCanonicalWindow(Into) only

  int Frames() const { return length; }
};
CanonicalWindow MakeCanonicalWindow(const std::vector<Frame>& frames,
                                    const std::vector<SceneObject>& objects);
// The same window, into `w`: its matrices keep their storage when it holds n frames (and the scene's
// objects), else grow to n rows or twice their rows, whichever is more.
void MakeCanonicalWindowInto(const std::vector<Frame>& frames, const std::vector<SceneObject>& objects,
                             CanonicalWindow* w);

struct Normalizer;

// Rows [begin, begin + count) of the window as VQ-VAE input: (count × kPoseFeatureDims).
Mat<float> PoseFeatures(const Normalizer& n, const CanonicalWindow& w, int begin, int count);
// The same rows' normalised poses alone, the VQ-VAE's reconstruction target: (count × 126).
Mat<float> PoseTargets(const Normalizer& n, const CanonicalWindow& w, int begin, int count);
// The gaze of codes [0, codes) of the window starting at frame `begin`: (codes × kGazeFeatureDims), the
// four frames of code t in row t.
Mat<float> GazeFeatures(const Normalizer& n, const CanonicalWindow& w, int begin, int codes);
Mat<float> ObjectFeatures(const Normalizer& n, const CanonicalWindow& w);  // (m × kObjectFeatureDims)
// The same into `out`: pose and gaze rows into kept rows, which keep their storage as the window grows;
// objects resized (Eigen keeps its storage when the size is the one it had).
void PoseFeaturesInto(const Normalizer& n, const CanonicalWindow& w, int begin, int count,
                      KeptRows<float>* out);
void GazeFeaturesInto(const Normalizer& n, const CanonicalWindow& w, int begin, int codes,
                      KeptRows<float>* out);
void ObjectFeaturesInto(const Normalizer& n, const CanonicalWindow& w, Mat<float>* out);

}  // namespace gazecast::model
