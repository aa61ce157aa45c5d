// One pre-LN transformer block: x + Attn(LN₁(x)), then + MLP(LN₂(x)) with a 4× GELU MLP.
#pragma once

#include <string>
#include <vector>

#include "gazecast/model/attention.hpp"
#include "gazecast/model/layer_norm.hpp"
#include "gazecast/model/layers.hpp"

namespace gazecast::model {

template <class S>
class TransformerBlock {
 public:
  TransformerBlock() = default;
  TransformerBlock(ParamArena<S>* arena, const std::string& name, int dim, int heads, int layers, Rng& rng);

  Mat<S> Forward(const Mat<S>& x);
  Mat<S> Backward(const Mat<S>& dy);
  Mat<S> Step(const Mat<S>& x, KvCache<S>* cache) const;
  // Row i of x is the next position of the sequence of caches[i] (CausalSelfAttention::StepEach).
  Mat<S> StepEach(const Mat<S>& x, const std::vector<KvCache<S>*>& caches) const;
  double Flops(int t) const { return attn_.Flops(t) + fc_.Flops(t) + proj_.Flops(t); }

 private:
  Mat<S> WithMlp(const Mat<S>& h) const;  // h + MLP(LN₂(h)), row by row

  LayerNorm<S> ln1_, ln2_;
  CausalSelfAttention<S> attn_;
  Linear<S> fc_, proj_;
  Gelu<S> gelu_;
};

}  // namespace gazecast::model
