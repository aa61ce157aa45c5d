#include "gazecast/model/normalizer.hpp"

namespace gazecast::model {

namespace {
constexpr double kMinPoseStd = 1e-3;   // m
constexpr double kMinPointStd = 0.05;  // m
}  // namespace

Normalizer Normalizer::Fit(const std::vector<FrameArrays>& trials) {
  Normalizer n;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(kPoseDims), sq = sum;
  Eigen::Vector3d gsum = Eigen::Vector3d::Zero(), gsq = gsum;
  double frames = 0;
  for (const auto& t : trials) {
    sum += t.poses.colwise().sum().transpose();
    sq += t.poses.array().square().matrix().colwise().sum().transpose();
    gsum += t.gaze.colwise().sum().transpose();
    gsq += t.gaze.array().square().matrix().colwise().sum().transpose();
    frames += static_cast<double>(t.poses.rows());
  }
  if (frames == 0) return n;
  n.pose_mean = sum / frames;
  n.pose_std =
      (sq / frames - n.pose_mean.cwiseProduct(n.pose_mean)).cwiseMax(0).cwiseSqrt().cwiseMax(kMinPoseStd);
  n.point_mean = gsum / frames;
  n.point_std =
      (gsq / frames - n.point_mean.cwiseProduct(n.point_mean)).cwiseMax(0).cwiseSqrt().cwiseMax(kMinPointStd);
  return n;
}

Eigen::MatrixXf Normalizer::Poses(const Eigen::MatrixXd& poses) const {
  return ((poses.rowwise() - pose_mean.transpose()).array().rowwise() / pose_std.transpose().array())
      .cast<float>();
}

Eigen::MatrixXd Normalizer::Denormalise(const Eigen::MatrixXf& normalised) const {
  return (normalised.cast<double>().array().rowwise() * pose_std.transpose().array()).matrix().rowwise() +
         pose_mean.transpose();
}

Eigen::MatrixXf Normalizer::Points(const Eigen::MatrixXd& xyz) const {
  Eigen::MatrixXf out(xyz.rows(), xyz.cols());
  for (int c = 0; c < xyz.cols(); ++c)
    out.col(c) = ((xyz.col(c).array() - point_mean(c % 3)) / point_std(c % 3)).cast<float>();
  return out;
}

}  // namespace gazecast::model
