// 1-D convolution over time with kernel, stride, dilation and zero padding, computed as im2col + GEMM.
// Input (T × C_in), output (T_out × C_out), T_out = (T + pad + pad_right − dilation·(k − 1) − 1) / stride +
// 1: `pad` zeros before the first frame, `pad_right` (default: the same as `pad`) after the last. A causal
// convolution pads only on the left, so output t depends on inputs up to t·stride + … only (vq_codec).
// The weight is stored (C_out × k × C_in) — PyTorch's (C_out × C_in × k) transposed in its last two axes.
#pragma once

#include <algorithm>
#include <string>

#include "gazecast/model/arena.hpp"
#include "gazecast/model/scratch.hpp"

namespace gazecast::model {

struct ConvShape {
  int in = 0, out = 0, kernel = 1, stride = 1, dilation = 1, pad = 0;
  int pad_right = -1;  // < 0: the same as pad
  int RightPad() const { return pad_right < 0 ? pad : pad_right; }
  int OutLength(int t) const { return (t + pad + RightPad() - dilation * (kernel - 1) - 1) / stride + 1; }
};

template <class S>
class Conv1d {
 public:
  Conv1d() = default;
  Conv1d(ParamArena<S>* arena, const std::string& name, const ConvShape& shape, Rng& rng);

  Mat<S> Forward(const Mat<S>& x);
  Mat<S> Backward(const Mat<S>& dy);
  Mat<S> Apply(const Mat<S>& x) const;
  // Rows [first, T_out) of Apply(x).
  Mat<S> ApplyRows(const Mat<S>& x, int first) const;
  // ApplyRows of the t_in rows (row-major, C_in wide) at x, written to y, which holds
  // max(0, T_out − first) × C_out values and does not overlap x; returns that row count.
  int ApplyInto(const S* x, int t_in, int first, S* y) const;
  // Brings y, Apply of an input whose rows before `changed` were those of the t_in rows (row-major, C_in
  // wide) at x, up to Apply of them: recomputes the rows that see row `changed` or a later one (and any y
  // lacks), keeps the others; returns the first row it recomputed. With a frozen arena every row is
  // Apply's to the bit (the kernel computes rows alone).
  int ApplyFrom(const S* x, int t_in, int changed, KeptRows<S>* y) const;
  // The first output row that sees input row `row` or a later one.
  int FirstOutputSeeing(int row) const;

  const ConvShape& shape() const { return shape_; }
  // Output row t is input row t times the weights: im2col would copy the input as it is.
  bool Pointwise() const {
    return shape_.kernel == 1 && shape_.stride == 1 && shape_.pad == 0 && shape_.RightPad() == 0;
  }
  double Flops(int t_in) const {
    return 2.0 * shape_.OutLength(t_in) * shape_.kernel * shape_.in * shape_.out;
  }

 private:
  Mat<S> Columns(const Mat<S>& x) const;  // im2col
  // im2col's rows [first, first + rows) of the t_in rows at x.
  void FillColumns(const S* x, int t_in, int first, int rows, S* cols) const;
  void AffineInto(const S* cols, int rows, S* y) const;  // y = cols (rows × k·C_in) · wᵀ + b

  ParamArena<S>* arena_ = nullptr;
  size_t w_ = 0, b_ = 0;
  ConvShape shape_;
  int t_in_ = 0;
  Mat<S> cols_;
};

}  // namespace gazecast::model
