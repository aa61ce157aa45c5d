// T2M-GPT's residual dilated block: x + Conv1×1(ReLU(Conv_k3,dilation d(ReLU(x)))).
#pragma once

#include <string>
#include <vector>

#include "gazecast/model/conv1d.hpp"
#include "gazecast/model/layers.hpp"

namespace gazecast::model {

template <class S>
class ResBlock {
 public:
  ResBlock() = default;
  // causal: the dilated convolution pads 2·dilation on the left and none on the right.
  ResBlock(ParamArena<S>* arena, const std::string& name, int width, int dilation, Rng& rng,
           bool causal = false);

  Mat<S> Forward(const Mat<S>& x);
  Mat<S> Backward(const Mat<S>& dy);
  Mat<S> Apply(const Mat<S>& x) const;
  void ApplyInPlace(S* x, int t) const;  // Apply of the t rows (row-major, width wide) at x, there
  // As Conv1d::ApplyFrom: y brought up to Apply(x), recomputing the rows that see row `changed` of x or a
  // later one; returns the first row recomputed.
  int ApplyFrom(const S* x, int t, int changed, KeptRows<S>* y) const;
  double Flops(int t) const { return dilated_.Flops(t) + pointwise_.Flops(t); }

 private:
  void AddBranch(const S* x, int t, int first, S* y) const;

  Relu<S> relu1_, relu2_;
  Conv1d<S> dilated_, pointwise_;
};

// `depth` blocks with dilations growth^(depth-1) … growth^0 (T2M-GPT's reverse_dilation).
template <class S>
std::vector<ResBlock<S>> MakeResStack(ParamArena<S>* arena, const std::string& name, int width, int depth,
                                      int growth, Rng& rng, bool causal = false);

}  // namespace gazecast::model
