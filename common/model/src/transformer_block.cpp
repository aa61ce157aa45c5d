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
void TransformerBlock<S>::AddMlp(Eigen::Map<Mat<S>> x, BlockBuffers<S>* b) const {
  ln2_.ApplyInto(x, &b->normed);
  fc_.ApplyInto(b->normed.Output(), &b->hidden);
  gelu_.ApplyInPlace(b->hidden.View());
  proj_.ApplyInto(b->hidden.Output(), &b->branch);
  x += b->branch.Output();
}

template <class S>
void TransformerBlock<S>::StepInPlace(Eigen::Map<Mat<S>> x, KvCache<S>* cache, BlockBuffers<S>* b) const {
  ln1_.ApplyInto(x, &b->normed);
  attn_.StepInto(b->normed.Output(), cache, &b->attention, &b->branch);
  x += b->branch.Output();
  AddMlp(x, b);
}

template <class S>
Mat<S> TransformerBlock<S>::Step(const Mat<S>& x, KvCache<S>* cache) const {
  Mat<S> y = x;
  BlockBuffers<S> buffers;
  StepInPlace(Eigen::Map<Mat<S>>(y.data(), y.rows(), y.cols()), cache, &buffers);
  return y;
}

template <class S>
void TransformerBlock<S>::StepEachInPlace(Eigen::Map<Mat<S>> x, const std::vector<KvCache<S>*>& caches,
                                          BlockBuffers<S>* b) const {
  ln1_.ApplyInto(x, &b->normed);
  attn_.StepEachInto(b->normed.Output(), caches, &b->attention, &b->branch);
  x += b->branch.Output();
  AddMlp(x, b);
}

template class TransformerBlock<float>;
template class TransformerBlock<double>;

}  // namespace gazecast::model
