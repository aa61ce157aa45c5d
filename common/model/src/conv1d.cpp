#include "gazecast/model/conv1d.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

#include "gazecast/model/scratch.hpp"

namespace gazecast::model {

template <class S>
Conv1d<S>::Conv1d(ParamArena<S>* arena, const std::string& name, const ConvShape& shape, Rng& rng)
    : arena_(arena), shape_(shape) {
  w_ = arena->Add(name + ".weight", {shape.out, shape.kernel, shape.in}, true);
  const int fan_in = shape.kernel * shape.in;
  arena->FillNormal(w_, static_cast<size_t>(shape.out) * fan_in, std::sqrt(1.0 / fan_in), rng);
  b_ = arena->Add(name + ".bias", {shape.out}, false);
}

// Row t − first of `cols` gets the k input rows that output step t sees, side by side (padding stays as
// it was: zeros).
template <class S>
void Conv1d<S>::FillColumns(const S* x, int t_in, int first, int rows, S* cols) const {
  const int width = shape_.kernel * shape_.in;
  for (int t = first; t < first + rows; ++t)
    for (int k = 0; k < shape_.kernel; ++k) {
      const int src = t * shape_.stride - shape_.pad + k * shape_.dilation;
      if (src >= 0 && src < t_in)
        std::copy_n(x + static_cast<size_t>(src) * shape_.in, shape_.in,
                    cols + static_cast<size_t>(t - first) * width + static_cast<size_t>(k) * shape_.in);
    }
}

template <class S>
Mat<S> Conv1d<S>::Columns(const Mat<S>& x) const {
  const int t_in = static_cast<int>(x.rows()), rows = shape_.OutLength(t_in);
  Mat<S> cols = Mat<S>::Zero(rows, shape_.kernel * shape_.in);
  FillColumns(x.data(), t_in, 0, rows, cols.data());
  return cols;
}

template <class S>
void Conv1d<S>::AffineInto(const S* cols, int rows, S* y) const {
  const ParamArena<S>& a = *arena_;  // read-only: a frozen arena refuses writable views
  const int width = shape_.kernel * shape_.in;
  if constexpr (std::is_same_v<S, float>) {  // the instruction-set dispatched kernels
    ArenaAffine(a, w_, cols, rows, width, shape_.out, a.Value(b_), y);
  } else {
    Eigen::Map<Mat<S>> ym(y, rows, shape_.out);
    ym.noalias() =
        Eigen::Map<const Mat<S>>(cols, rows, width) * a.ValueMat(w_, shape_.out, width).transpose();
    ym.rowwise() += a.ValueRow(b_, shape_.out);
  }
}

template <class S>
Mat<S> Conv1d<S>::Apply(const Mat<S>& x) const {
  return ApplyRows(x, 0);
}

template <class S>
Mat<S> Conv1d<S>::ApplyRows(const Mat<S>& x, int first) const {
  Mat<S> y(std::max(0, shape_.OutLength(static_cast<int>(x.rows())) - first), shape_.out);
  ApplyInto(x.data(), static_cast<int>(x.rows()), first, y.data());
  return y;
}

template <class S>
int Conv1d<S>::ApplyInto(const S* x, int t_in, int first, S* y) const {
  const int rows = std::max(0, shape_.OutLength(t_in) - first);
  if (Pointwise()) {
    AffineInto(x + static_cast<size_t>(first) * shape_.in, rows, y);
    return rows;
  }
  thread_local std::vector<S> cols_buffer;  // im2col's rows
  const size_t size = static_cast<size_t>(rows) * shape_.kernel * shape_.in;
  S* cols = Grown(cols_buffer, size);
  std::fill_n(cols, size, S(0));
  FillColumns(x, t_in, first, rows, cols);
  AffineInto(cols, rows, y);
  return rows;
}

template <class S>
int Conv1d<S>::FirstOutputSeeing(int row) const {
  // Output t sees inputs up to t·stride − pad + (k − 1)·dilation.
  const int reach = row + shape_.pad - (shape_.kernel - 1) * shape_.dilation;
  return reach <= 0 ? 0 : (reach + shape_.stride - 1) / shape_.stride;
}

template <class S>
int Conv1d<S>::ApplyFrom(const S* x, int t_in, int changed, KeptRows<S>* y) const {
  const int t_out = shape_.OutLength(t_in);
  const int first = std::min({FirstOutputSeeing(changed), y->RowsOf(shape_.out), t_out});
  y->Resize(t_out, shape_.out);
  if (first < t_out) ApplyInto(x, t_in, first, y->values.data() + static_cast<size_t>(first) * shape_.out);
  return first;
}

template <class S>
Mat<S> Conv1d<S>::Forward(const Mat<S>& x) {
  t_in_ = static_cast<int>(x.rows());
  cols_ = Columns(x);
  Mat<S> y(cols_.rows(), shape_.out);
  AffineInto(cols_.data(), static_cast<int>(cols_.rows()), y.data());
  return y;
}

template <class S>
Mat<S> Conv1d<S>::Backward(const Mat<S>& dy) {
  const int width = shape_.kernel * shape_.in;
  arena_->GradMat(w_, shape_.out, width).noalias() += dy.transpose() * cols_;
  arena_->GradRow(b_, shape_.out) += dy.colwise().sum();
  const Mat<S> dcols = dy * arena_->ValueMat(w_, shape_.out, width);
  Mat<S> dx = Mat<S>::Zero(t_in_, shape_.in);
  for (int t = 0; t < dcols.rows(); ++t)
    for (int k = 0; k < shape_.kernel; ++k) {
      const int src = t * shape_.stride - shape_.pad + k * shape_.dilation;
      if (src >= 0 && src < t_in_) dx.row(src) += dcols.block(t, k * shape_.in, 1, shape_.in);
    }
  return dx;
}

template class Conv1d<float>;
template class Conv1d<double>;

}  // namespace gazecast::model
