// One pre-LN transformer block: x + Attn(LN₁(x)), then + MLP(LN₂(x)) with a 4× GELU MLP.
#pragma once

#include <string>
#include <vector>

#include "gazecast/model/attention.hpp"
#include "gazecast/model/layer_norm.hpp"
#include "gazecast/model/layers.hpp"

namespace gazecast::model {

template <class S>
struct BlockBuffers {
  AttentionBuffers<S> attention;
  // LN(x); a branch's output before it is added to x; the MLP's hidden layer.
  KeptRows<S> normed, branch, hidden;
};

template <class S>
class TransformerBlock {
 public:
  TransformerBlock() = default;
  TransformerBlock(ParamArena<S>* arena, const std::string& name, int dim, int heads, int layers, Rng& rng);

  Mat<S> Forward(const Mat<S>& x);
  Mat<S> Backward(const Mat<S>& dy);
  Mat<S> Step(const Mat<S>& x, KvCache<S>* cache) const;
  // Step on the rows x views, the intermediates in `buffers`: with buffers kept from a step of as many rows
  // or more, no allocation. The same numbers as Step, to the bit.
  void StepInPlace(Eigen::Map<Mat<S>> x, KvCache<S>* cache, BlockBuffers<S>* buffers) const;
  // Row i of x is the next position of the sequence of caches[i] (CausalSelfAttention::StepEachInto).
  void StepEachInPlace(Eigen::Map<Mat<S>> x, const std::vector<KvCache<S>*>& caches,
                       BlockBuffers<S>* buffers) const;
  double Flops(int t) const { return attn_.Flops(t) + fc_.Flops(t) + proj_.Flops(t); }

 private:
  void AddMlp(Eigen::Map<Mat<S>> x, BlockBuffers<S>* buffers) const;  // x += MLP(LN₂(x)), row by row

  LayerNorm<S> ln1_, ln2_;
  CausalSelfAttention<S> attn_;
  Linear<S> fc_, proj_;
  Gelu<S> gelu_;
};

}  // namespace gazecast::model
