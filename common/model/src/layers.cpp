#include "gazecast/model/layers.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace gazecast::model {

template <class S>
Mat<S> Relu<S>::Apply(const Mat<S>& x) const {
  return Apply(Mat<S>(x));
}

template <class S>
Mat<S> Relu<S>::Apply(Mat<S>&& x) const {
  x = x.cwiseMax(S(0));
  return std::move(x);
}

template <class S>
void Relu<S>::ApplyInPlace(S* x, int rows, int cols) const {
  Eigen::Map<Mat<S>> m(x, rows, cols);
  m = m.cwiseMax(S(0));
}

template <class S>
Mat<S> Relu<S>::Forward(const Mat<S>& x) {
  x_ = x;
  return Apply(x);
}

template <class S>
Mat<S> Relu<S>::Backward(const Mat<S>& dy) const {
  return (x_.array() > S(0)).select(dy, S(0));
}

namespace {
constexpr double kGeluC = 0.7978845608028654;  // sqrt(2 / pi)
}

template <class S>
Mat<S> Gelu<S>::Forward(const Mat<S>& x) {
  x_ = x;
  return Apply(x);
}

template <class S>
Mat<S> Gelu<S>::Apply(const Mat<S>& x) const {
  return Apply(Mat<S>(x));
}

template <class S>
Mat<S> Gelu<S>::Apply(Mat<S>&& x) const {
  ApplyInPlace(x.data(), static_cast<int>(x.rows()), static_cast<int>(x.cols()));
  return std::move(x);
}

template <class S>
void Gelu<S>::ApplyInPlace(S* x, int rows, int cols) const {
  Eigen::Map<Mat<S>> m(x, rows, cols);
  const auto v = m.array();
  m = (S(0.5) * v * (S(1) + (S(kGeluC) * (v + S(0.044715) * v.cube())).tanh())).matrix();
}

template <class S>
Mat<S> Gelu<S>::Backward(const Mat<S>& dy) const {
  const Mat<S> local = x_.unaryExpr([](S v) {
    const S u = S(kGeluC) * (v + S(0.044715) * v * v * v);
    const S t = std::tanh(u);
    const S du = S(kGeluC) * (S(1) + S(3 * 0.044715) * v * v);
    return S(0.5) * (S(1) + t) + S(0.5) * v * (S(1) - t * t) * du;
  });
  return dy.cwiseProduct(local);
}

template <class S>
Mat<S> Upsample2<S>::Forward(const Mat<S>& x) const {
  Mat<S> y(2 * x.rows(), x.cols());
  ApplyInto(x.data(), static_cast<int>(x.rows()), static_cast<int>(x.cols()), y.data());
  return y;
}

template <class S>
void Upsample2<S>::ApplyInto(const S* x, int rows, int cols, S* y) const {
  const size_t width = static_cast<size_t>(cols);
  for (size_t t = 0; t < static_cast<size_t>(rows); ++t) {
    std::copy_n(x + t * width, width, y + 2 * t * width);
    std::copy_n(x + t * width, width, y + (2 * t + 1) * width);
  }
}

template <class S>
Mat<S> Upsample2<S>::Backward(const Mat<S>& dy) const {
  Mat<S> dx(dy.rows() / 2, dy.cols());
  for (Eigen::Index t = 0; t < dx.rows(); ++t) dx.row(t) = dy.row(2 * t) + dy.row(2 * t + 1);
  return dx;
}

template class Relu<float>;
template class Relu<double>;
template class Gelu<float>;
template class Gelu<double>;
template class Upsample2<float>;
template class Upsample2<double>;

}  // namespace gazecast::model
