// Per-dimension normalisation statistics, fitted on the training frames in their canonical frames and
// stored in the model file: poses (126 dims) and points (gaze and object key points share one xyz mean and
// scale).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "gazecast/core/trial.hpp"
#include "gazecast/model/features.hpp"
#include "gazecast/model/scratch.hpp"

namespace gazecast::model {

struct Normalizer {
  Eigen::VectorXd pose_mean = Eigen::VectorXd::Zero(kPoseDims);
  Eigen::VectorXd pose_std = Eigen::VectorXd::Ones(kPoseDims);
  Eigen::Vector3d point_mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d point_std = Eigen::Vector3d::Ones();

  // From the frames observed (flags set) in the windows: held and never-observed values do not count.
  static Normalizer Fit(const std::vector<CanonicalWindow>& windows);

  // One pose normalised, into the kPoseDims values at `out`.
  void PoseInto(const Eigen::Matrix<double, 1, kPoseDims>& pose, float* out) const;
  Eigen::MatrixXd Denormalise(const Mat<float>& normalised) const;
  void DenormaliseInto(const Eigen::Map<const Mat<float>>& normalised, KeptRows<double>* poses) const;
  // One coordinate of a point (gaze, object key points) normalised by its axis.
  float Point(double coordinate, int axis) const {
    return static_cast<float>((coordinate - point_mean(axis)) / point_std(axis));
  }
};

}  // namespace gazecast::model
