#include "gazecast/model/transformer_block.hpp"

#include <cmath>

namespace gazecast::model {

template <class S>
TransformerBlock<S>::TransformerBlock(ParamArena<S>* arena, const std::string& name, int dim, int heads,
                                      int layers, Rng& rng) {
  const double residual_sd = 0.02 / std::sqrt(2.0 * layers);  // GPT-2's scaled init of residual outputs
  ln1_ = LayerNorm<S>(arena, name + ".ln1", dim);
  attn_ = CausalSelfAttention<S>(arena, name + ".attn", dim, heads, rng, residual_sd);
  ln2_ = LayerNorm<S>(arena, name + ".ln2", dim);
  fc_ = Linear<S>(arena, name + ".mlp.fc", dim, 4 * dim, rng);
  proj_ = Linear<S>(arena, name + ".mlp.proj", 4 * dim, dim, rng);
  const ParamInfo* w = arena->Find(name + ".mlp.proj.weight");
  arena->FillNormal(w->offset, w->size, residual_sd, rng);
}

template <class S>
Mat<S> TransformerBlock<S>::Forward(const Mat<S>& x) {
  const Mat<S> h = x + attn_.Forward(ln1_.Forward(x));
  return h + proj_.Forward(gelu_.Forward(fc_.Forward(ln2_.Forward(h))));
}

template <class S>
Mat<S> TransformerBlock<S>::Backward(const Mat<S>& dy) {
  const Mat<S> dh = dy + ln2_.Backward(fc_.Backward(gelu_.Backward(proj_.Backward(dy))));
  return dh + ln1_.Backward(attn_.Backward(dh));
}

template <class S>
void TransformerBlock<S>::AddMlp(Mat<S>* x, BlockBuffers<S>* b) const {
  ln2_.ApplyInto(*x, &b->normed);
  fc_.ApplyInto(b->normed, &b->hidden);
  gelu_.ApplyInPlace(&b->hidden);
  proj_.ApplyInto(b->hidden, &b->branch);
  *x += b->branch;
}

template <class S>
void TransformerBlock<S>::StepInPlace(Mat<S>* x, KvCache<S>* cache, BlockBuffers<S>* b) const {
  ln1_.ApplyInto(*x, &b->normed);
  attn_.StepInto(b->normed, cache, &b->attention, &b->branch);
  *x += b->branch;
  AddMlp(x, b);
}

template <class S>
Mat<S> TransformerBlock<S>::Step(const Mat<S>& x, KvCache<S>* cache) const {
  Mat<S> y = x;
  BlockBuffers<S> buffers;
  StepInPlace(&y, cache, &buffers);
  return y;
}

template <class S>
void TransformerBlock<S>::StepEachInPlace(Mat<S>* x, const std::vector<KvCache<S>*>& caches,
                                          BlockBuffers<S>* b) const {
  ln1_.ApplyInto(*x, &b->normed);
  attn_.StepEachInto(b->normed, caches, &b->attention, &b->branch);
  *x += b->branch;
  AddMlp(x, b);
}

template class TransformerBlock<float>;
template class TransformerBlock<double>;

}  // namespace gazecast::model
