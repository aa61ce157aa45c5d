// y = x Wᵀ + b over the rows of x; W is (out × in) as in PyTorch.
#pragma once

#include <string>

#include "gazecast/model/arena.hpp"
#include "gazecast/model/scratch.hpp"

namespace gazecast::model {

template <class S>
class Linear {
 public:
  Linear() = default;
  Linear(ParamArena<S>* arena, const std::string& name, int in, int out, Rng& rng, bool bias = true);

  Mat<S> Forward(const Mat<S>& x);
  Mat<S> Backward(const Mat<S>& dy);
  // Forward without keeping the input, for inference steps.
  Mat<S> Apply(const RowsRef<S>& x) const;
  // Apply into y (a Mat or KeptRows, Shaped to rows × out), which allocates nothing once y holds as many
  // rows (a Mat: exactly as many). y ≠ x.
  template <class Out>
  void ApplyInto(const RowsRef<S>& x, Out* y) const {
    const S* rows = ContiguousData(x);  // refused before y changes
    ApplyTo(x, rows, Shaped(y, x.rows(), out_));
  }

  int in() const { return in_; }
  int out() const { return out_; }
  double Flops(int rows) const { return 2.0 * rows * in_ * out_; }

 private:
  void ApplyTo(const RowsRef<S>& x, const S* rows, Eigen::Map<Mat<S>> y) const;  // rows: x's, contiguous

  ParamArena<S>* arena_ = nullptr;
  size_t w_ = 0, b_ = 0;
  int in_ = 0, out_ = 0;
  bool bias_ = true;
  Mat<S> x_;
};

}  // namespace gazecast::model
