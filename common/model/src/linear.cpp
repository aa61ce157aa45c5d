#include "gazecast/model/linear.hpp"

#include <cmath>
#include <type_traits>

namespace gazecast::model {

template <class S>
Linear<S>::Linear(ParamArena<S>* arena, const std::string& name, int in, int out, Rng& rng, bool bias)
    : arena_(arena), in_(in), out_(out), bias_(bias) {
  w_ = arena->Add(name + ".weight", {out, in}, true);
  arena->FillNormal(w_, static_cast<size_t>(out) * in, 1.0 / std::sqrt(static_cast<double>(in)), rng);
  if (bias_) b_ = arena->Add(name + ".bias", {out}, false);
}

template <class S>
Mat<S> Linear<S>::Apply(const RowsRef<S>& x) const {
  Mat<S> y;
  ApplyInto(x, &y);
  return y;
}

template <class S>
void Linear<S>::ApplyTo(const RowsRef<S>& x, const S* rows, Eigen::Map<Mat<S>> y) const {
  const ParamArena<S>* a = arena_;
  if constexpr (std::is_same_v<S, float>) {  // the instruction-set dispatched kernels
    ArenaAffine(*a, w_, rows, static_cast<int>(x.rows()), in_, out_, bias_ ? a->Value(b_) : nullptr,
                y.data());
  } else {
    y.noalias() = x * a->ValueMat(w_, out_, in_).transpose();
    if (bias_) y.rowwise() += a->ValueRow(b_, out_);
  }
}

template <class S>
Mat<S> Linear<S>::Forward(const Mat<S>& x) {
  x_ = x;
  return Apply(x);
}

template <class S>
Mat<S> Linear<S>::Backward(const Mat<S>& dy) {
  arena_->GradMat(w_, out_, in_).noalias() += dy.transpose() * x_;
  if (bias_) arena_->GradRow(b_, out_) += dy.colwise().sum();
  return dy * arena_->ValueMat(w_, out_, in_);
}

template class Linear<float>;
template class Linear<double>;

}  // namespace gazecast::model
