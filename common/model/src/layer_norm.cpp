#include "gazecast/model/layer_norm.hpp"

#include <cmath>

namespace gazecast::model {

namespace {
constexpr double kEps = 1e-5;
}

template <class S>
LayerNorm<S>::LayerNorm(ParamArena<S>* arena, const std::string& name, int channels)
    : arena_(arena), c_(channels) {
  g_ = arena->Add(name + ".weight", {channels}, false);
  arena->Fill(g_, channels, S(1));
  b_ = arena->Add(name + ".bias", {channels}, false);
}

template <class S>
Mat<S> LayerNorm<S>::Apply(const Mat<S>& x) const {
  Mat<S> y;
  ApplyInto(x, &y);
  return y;
}

template <class S>
void LayerNorm<S>::ApplyTo(const RowsRef<S>& x, Eigen::Map<Mat<S>> y) const {
  const ParamArena<S>* a = arena_;
  for (Eigen::Index t = 0; t < x.rows(); ++t) {  // a row's statistics are taken before it is written
    const S mean = x.row(t).mean();
    const S var = (x.row(t).array() - mean).square().mean();
    y.row(t) = (x.row(t).array() - mean) / std::sqrt(var + S(kEps));
  }
  y.array().rowwise() *= a->ValueRow(g_, c_).array();
  y.rowwise() += a->ValueRow(b_, c_);
}

template <class S>
Mat<S> LayerNorm<S>::Forward(const Mat<S>& x) {
  xhat_.resize(x.rows(), x.cols());
  rstd_.resize(x.rows());
  for (Eigen::Index t = 0; t < x.rows(); ++t) {
    const S mean = x.row(t).mean();
    const S var = (x.row(t).array() - mean).square().mean();
    rstd_(t) = S(1) / std::sqrt(var + S(kEps));
    xhat_.row(t) = (x.row(t).array() - mean) * rstd_(t);
  }
  Mat<S> y = xhat_;
  y.array().rowwise() *= arena_->ValueRow(g_, c_).array();
  y.rowwise() += arena_->ValueRow(b_, c_);
  return y;
}

template <class S>
Mat<S> LayerNorm<S>::Backward(const Mat<S>& dy) {
  arena_->GradRow(g_, c_) += dy.cwiseProduct(xhat_).colwise().sum();
  arena_->GradRow(b_, c_) += dy.colwise().sum();
  Mat<S> dxhat = dy;
  dxhat.array().rowwise() *= arena_->ValueRow(g_, c_).array();
  Mat<S> dx(dy.rows(), dy.cols());
  for (Eigen::Index t = 0; t < dy.rows(); ++t) {
    const S mean_d = dxhat.row(t).mean();
    const S mean_dx = dxhat.row(t).cwiseProduct(xhat_.row(t)).mean();
    dx.row(t) = rstd_(t) * (dxhat.row(t).array() - mean_d - xhat_.row(t).array() * mean_dx);
  }
  return dx;
}

template class LayerNorm<float>;
template class LayerNorm<double>;

}  // namespace gazecast::model
