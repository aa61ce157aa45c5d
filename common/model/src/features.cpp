#include "gazecast/model/features.hpp"

#include <algorithm>
#include <utility>

#include "gazecast/core/held_frames.hpp"
#include "gazecast/model/normalizer.hpp"

namespace gazecast::model {

CanonicalWindow MakeCanonicalWindow(const std::vector<Frame>& frames,
                                    const std::vector<SceneObject>& objects) {
  CanonicalWindow w;
  MakeCanonicalWindowInto(frames, objects, &w);
  return w;
}

void MakeCanonicalWindowInto(const std::vector<Frame>& frames, const std::vector<SceneObject>& objects,
                             CanonicalWindow* into) {
  const int n = static_cast<int>(frames.size());
  thread_local std::vector<Frame> held;  // read only in this call; its capacity is kept for the next
  HoldLastTrackedInto(frames, &held);
  CanonicalWindow& w = *into;
  w.frame = CanonicalFrame::Of(held, objects);
  w.length = 0;  // until its rows are sized (a resize may throw)
  if (w.poses.rows() < n) {
    const Eigen::Index rows = std::max<Eigen::Index>(n, 2 * w.poses.rows());
    w.poses.resize(rows, kPoseDims);
    w.gaze.resize(rows, 3);
    w.tracked.resize(rows, 2);
    w.gaze_valid.resize(rows);
  }
  w.poses.topRows(n).setZero();
  w.gaze.topRows(n).setZero();
  w.tracked.topRows(n).setZero();
  w.gaze_valid.head(n).setZero();
  w.length = n;
  bool seen[2] = {false, false}, gaze_seen = false;
  for (const Frame& f : frames) {
    for (int s = 0; s < 2; ++s) seen[s] |= f.tracked[s];
    gaze_seen |= f.gaze_valid;
  }
  for (int t = 0; t < n; ++t) {
    const Pose canonical = w.frame.ToCanonical(held[t].joints);
    for (int s = 0; s < 2; ++s) {
      if (seen[s])
        w.poses.block(t, s * kHandDims, 1, kHandDims) =
            canonical.segment(s * kHandDims, kHandDims).transpose();
      w.tracked(t, s) = frames[t].tracked[s] ? 1.0 : 0.0;
    }
    if (gaze_seen) w.gaze.row(t) = w.frame.ToCanonical(held[t].gaze).transpose();
    w.gaze_valid(t) = frames[t].gaze_valid ? 1.0 : 0.0;
  }
  w.objects.resize(static_cast<int>(objects.size()), kObjectFeatureDims);
  for (size_t o = 0; o < objects.size(); ++o) {
    const auto& points = objects[o].keypoints;
    for (int k = 0; k < kMaxKeypoints; ++k) {
      const Eigen::Vector3d p =
          points.empty() ? Eigen::Vector3d::Zero() : points[std::min<size_t>(k, points.size() - 1)];
      w.objects.block<1, 3>(static_cast<int>(o), 3 * k) = w.frame.ToCanonical(p).transpose();
    }
  }
}

namespace {

// Row r of the window, rows outside it holding the nearest one (a window shorter than its codes).
int Row(const CanonicalWindow& w, int r) {
  return std::clamp(r, 0, w.Frames() - 1);
}

// Rows [begin, begin + count) of the window's poses, normalised, into the first kPoseDims columns of `out`.
void NormalisedPoses(const Normalizer& n, const CanonicalWindow& w, int begin, int count, Mat<float>* out) {
  static_assert(Mat<float>::IsRowMajor, "a row's values are contiguous");
  for (int i = 0; i < count; ++i) n.PoseInto(w.poses.row(Row(w, begin + i)), out->row(i).data());
}

}  // namespace

Mat<float> PoseTargets(const Normalizer& n, const CanonicalWindow& w, int begin, int count) {
  Mat<float> out(count, kPoseDims);
  NormalisedPoses(n, w, begin, count, &out);
  return out;
}

void PoseFeaturesInto(const Normalizer& n, const CanonicalWindow& w, int begin, int count,
                      KeptRows<float>* out) {
  out->Resize(count, kPoseFeatureDims);
  Mat<float>& rows = out->values;
  NormalisedPoses(n, w, begin, count, &rows);
  for (int i = 0; i < count; ++i) rows.row(i).tail<2>() = w.tracked.row(Row(w, begin + i)).cast<float>();
}

void GazeFeaturesInto(const Normalizer& n, const CanonicalWindow& w, int begin, int codes,
                      KeptRows<float>* out) {
  out->Resize(codes, kGazeFeatureDims);
  Mat<float>& rows = out->values;
  for (int c = 0; c < codes; ++c)
    for (int f = 0; f < kFramesPerCode; ++f) {
      const int r = Row(w, begin + c * kFramesPerCode + f);
      for (int axis = 0; axis < 3; ++axis)
        rows(c, kGazeFrameDims * f + axis) = n.Point(w.gaze(r, axis), axis);
      rows(c, kGazeFrameDims * f + 3) = static_cast<float>(w.gaze_valid(r));
    }
}

void ObjectFeaturesInto(const Normalizer& n, const CanonicalWindow& w, Mat<float>* out) {
  out->resize(w.objects.rows(), w.objects.cols());
  for (Eigen::Index r = 0; r < w.objects.rows(); ++r)
    for (int c = 0; c < w.objects.cols(); ++c) (*out)(r, c) = n.Point(w.objects(r, c), c % 3);
}

Mat<float> PoseFeatures(const Normalizer& n, const CanonicalWindow& w, int begin, int count) {
  KeptRows<float> out;  // new: exactly `count` rows
  PoseFeaturesInto(n, w, begin, count, &out);
  return std::move(out.values);
}

Mat<float> GazeFeatures(const Normalizer& n, const CanonicalWindow& w, int begin, int codes) {
  KeptRows<float> out;  // new: exactly `codes` rows
  GazeFeaturesInto(n, w, begin, codes, &out);
  return std::move(out.values);
}

Mat<float> ObjectFeatures(const Normalizer& n, const CanonicalWindow& w) {
  Mat<float> out;
  ObjectFeaturesInto(n, w, &out);
  return out;
}

}  // namespace gazecast::model
