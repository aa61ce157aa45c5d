// Layer normalisation over the channels of each row, with gain and bias.
#pragma once

#include <string>

#include "gazecast/model/arena.hpp"
#include "gazecast/model/scratch.hpp"

namespace gazecast::model {

template <class S>
class LayerNorm {
 public:
  LayerNorm() = default;
  LayerNorm(ParamArena<S>* arena, const std::string& name, int channels);

  Mat<S> Forward(const Mat<S>& x);
  Mat<S> Backward(const Mat<S>& dy);
  Mat<S> Apply(const Mat<S>& x) const;
  // Apply into y (a Mat or KeptRows, Shaped to x's shape), which allocates nothing once y holds as many rows
  // (a Mat: exactly as many).
  template <class Out>
  void ApplyInto(const RowsRef<S>& x, Out* y) const {
    ApplyTo(x, Shaped(y, x.rows(), x.cols()));
  }

 private:
  void ApplyTo(const RowsRef<S>& x, Eigen::Map<Mat<S>> y) const;  // y may be x

  ParamArena<S>* arena_ = nullptr;
  size_t g_ = 0, b_ = 0;
  int c_ = 0;
  Mat<S> xhat_;
  Vec<S> rstd_;
};

}  // namespace gazecast::model
