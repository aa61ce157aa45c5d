#include "gazecast/model/normalizer.hpp"

namespace gazecast::model {

namespace {
constexpr double kMinPoseStd = 1e-3;   // m
constexpr double kMinPointStd = 0.05;  // m
}  // namespace

Normalizer Normalizer::Fit(const std::vector<CanonicalWindow>& windows) {
  Normalizer n;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(kPoseDims), sq = sum, count = sum;
  Eigen::Vector3d gsum = Eigen::Vector3d::Zero(), gsq = gsum;
  double gaze_count = 0;
  for (const auto& w : windows)
    for (int t = 0; t < w.Frames(); ++t) {
      for (int s = 0; s < 2; ++s) {
        if (w.tracked(t, s) == 0) continue;
        const auto hand = w.poses.row(t).segment(s * kHandDims, kHandDims).transpose();
        sum.segment(s * kHandDims, kHandDims) += hand;
        sq.segment(s * kHandDims, kHandDims) += hand.cwiseProduct(hand);
        count.segment(s * kHandDims, kHandDims).array() += 1;
      }
      if (w.gaze_valid(t) == 0) continue;
      gsum += w.gaze.row(t).transpose();
      gsq += w.gaze.row(t).transpose().cwiseProduct(w.gaze.row(t).transpose());
      ++gaze_count;
    }
  if (count.minCoeff() > 0) {
    n.pose_mean = sum.cwiseQuotient(count);
    n.pose_std = (sq.cwiseQuotient(count) - n.pose_mean.cwiseProduct(n.pose_mean))
                     .cwiseMax(0)
                     .cwiseSqrt()
                     .cwiseMax(kMinPoseStd);
  }
  if (gaze_count > 0) {
    n.point_mean = gsum / gaze_count;
    n.point_std = (gsq / gaze_count - n.point_mean.cwiseProduct(n.point_mean))
                      .cwiseMax(0)
                      .cwiseSqrt()
                      .cwiseMax(kMinPointStd);
  }
  return n;
}

void Normalizer::PoseInto(const Eigen::Matrix<double, 1, kPoseDims>& pose, float* out) const {
  Eigen::Map<Eigen::Matrix<float, 1, kPoseDims>> normalised(out);
  normalised = ((pose - pose_mean.transpose()).array() / pose_std.transpose().array()).cast<float>();
}

Eigen::MatrixXd Normalizer::Denormalise(const Mat<float>& normalised) const {
  KeptRows<double> poses;
  DenormaliseInto({normalised.data(), normalised.rows(), normalised.cols()}, &poses);
  return poses.values;
}

void Normalizer::DenormaliseInto(const Eigen::Map<const Mat<float>>& normalised,
                                 KeptRows<double>* poses) const {
  poses->Assign(
      (normalised.cast<double>().array().rowwise() * pose_std.transpose().array()).matrix().rowwise() +
      pose_mean.transpose());
}

}  // namespace gazecast::model
