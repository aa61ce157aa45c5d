#include "gazecast/model/loss.hpp"

#include <cmath>

namespace gazecast::model {

template <class S>
S WeightedCrossEntropy(const Mat<S>& logits, const std::vector<int>& targets, const std::vector<S>& weights,
                       Mat<S>* dlogits) {
  S total_weight = 0, loss = 0;
  for (S w : weights) total_weight += w;
  if (dlogits) dlogits->setZero(logits.rows(), logits.cols());
  for (Eigen::Index t = 0; t < logits.rows(); ++t) {
    const S top = logits.row(t).maxCoeff();
    RowVec<S> p = (logits.row(t).array() - top).exp();
    const S sum = p.sum();
    p /= sum;
    const S w = weights[t] / total_weight;
    loss -= w * (logits(t, targets[t]) - top - std::log(sum));
    if (dlogits) {
      dlogits->row(t) = w * p;
      (*dlogits)(t, targets[t]) -= w;
    }
  }
  return loss;
}

template <class S>
S SmoothL1(const Mat<S>& pred, const Mat<S>& target, S beta, Mat<S>* dpred) {
  const Mat<S> d = pred - target;
  const S n = static_cast<S>(d.size());
  S loss = 0;
  if (dpred) dpred->resize(d.rows(), d.cols());
  for (Eigen::Index i = 0; i < d.rows(); ++i)
    for (Eigen::Index j = 0; j < d.cols(); ++j) {
      const S v = d(i, j), a = std::abs(v);
      loss += a < beta ? S(0.5) * v * v / beta : a - S(0.5) * beta;
      if (dpred) (*dpred)(i, j) = (a < beta ? v / beta : (v > 0 ? S(1) : S(-1))) / n;
    }
  return loss / n;
}

template float WeightedCrossEntropy(const Mat<float>&, const std::vector<int>&, const std::vector<float>&,
                                    Mat<float>*);
template double WeightedCrossEntropy(const Mat<double>&, const std::vector<int>&, const std::vector<double>&,
                                     Mat<double>*);
template float SmoothL1(const Mat<float>&, const Mat<float>&, float, Mat<float>*);
template double SmoothL1(const Mat<double>&, const Mat<double>&, double, Mat<double>*);

}  // namespace gazecast::model
