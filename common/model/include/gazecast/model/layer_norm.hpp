// Layer normalisation over the channels of each row, with gain and bias.
#pragma once

#include <string>

#include "gazecast/model/arena.hpp"

namespace gazecast::model {

template <class S>
class LayerNorm {
 public:
  LayerNorm() = default;
  LayerNorm(ParamArena<S>* arena, const std::string& name, int channels);

  Mat<S> Forward(const Mat<S>& x);
  Mat<S> Backward(const Mat<S>& dy);
  Mat<S> Apply(const Mat<S>& x) const;
  // Apply into y, resized to x's shape (a kept y of that shape allocates nothing); y may be x.
  void ApplyInto(const Mat<S>& x, Mat<S>* y) const;

 private:
  ParamArena<S>* arena_ = nullptr;
  size_t g_ = 0, b_ = 0;
  int c_ = 0;
  Mat<S> xhat_;
  Vec<S> rstd_;
};

}  // namespace gazecast::model
