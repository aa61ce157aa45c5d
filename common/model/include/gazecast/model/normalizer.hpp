// Per-dimension normalisation statistics, fitted on the training frames and stored in the model file:
// poses (126 dims) and world points (gaze and object key points share one xyz mean and scale).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "gazecast/model/sequence.hpp"

namespace gazecast::model {

struct Normalizer {
  Eigen::VectorXd pose_mean = Eigen::VectorXd::Zero(kPoseDims);
  Eigen::VectorXd pose_std = Eigen::VectorXd::Ones(kPoseDims);
  Eigen::Vector3d point_mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d point_std = Eigen::Vector3d::Ones();

  static Normalizer Fit(const std::vector<FrameArrays>& trials);

  Eigen::MatrixXf Poses(const Eigen::MatrixXd& poses) const;  // (n × 126) → normalised
  Eigen::MatrixXd Denormalise(const Eigen::MatrixXf& normalised) const;
  Eigen::MatrixXf Points(const Eigen::MatrixXd& xyz_columns) const;  // (n × 3k) xyz triples
};

}  // namespace gazecast::model
