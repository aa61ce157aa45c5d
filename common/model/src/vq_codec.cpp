#include "gazecast/model/vq_codec.hpp"

#include <string>
#include <utility>
#include <vector>

#include "gazecast/model/scratch.hpp"

namespace gazecast::model {

template <class S>
VqEncoder<S>::VqEncoder(ParamArena<S>* arena, const VqConfig& c, int input_dims, Rng& rng) {
  // Causal: every k3 convolution pads 2 on the left (none on the right); the k4 stride-2 ones pad 2 on
  // the left, so downsampled step j sees input steps up to 2j + 1, and code i frames up to 4i + 3.
  const bool causal = c.causal_encoder;
  const int k3_left = causal ? 2 : 1, k3_right = causal ? 0 : 1;
  const int k4_left = causal ? 2 : 1, k4_right = causal ? 0 : 1;
  in_ = Conv1d<S>(arena, "enc.in", {input_dims, c.width, 3, 1, 1, k3_left, k3_right}, rng);
  for (int level = 0; level < 2; ++level) {
    const std::string name = "enc.down" + std::to_string(level);
    down_[level] = Conv1d<S>(arena, name + ".conv", {c.width, c.width, 4, 2, 1, k4_left, k4_right}, rng);
    res_[level] = MakeResStack(arena, name + ".res", c.width, c.res_depth, c.dilation_growth, rng, causal);
  }
  out_ = Conv1d<S>(arena, "enc.out", {c.width, c.code_dim, 3, 1, 1, k3_left, k3_right}, rng);
}

template <class S>
Mat<S> VqEncoder<S>::Forward(const Mat<S>& x) {
  Mat<S> h = relu_.Forward(in_.Forward(x));
  for (int level = 0; level < 2; ++level) {
    h = down_[level].Forward(h);
    for (auto& block : res_[level]) h = block.Forward(h);
  }
  return out_.Forward(h);
}

template <class S>
Mat<S> VqEncoder<S>::Backward(const Mat<S>& de) {
  Mat<S> d = out_.Backward(de);
  for (int level = 1; level >= 0; --level) {
    for (auto it = res_[level].rbegin(); it != res_[level].rend(); ++it) d = it->Backward(d);
    d = down_[level].Backward(d);
  }
  return in_.Backward(relu_.Backward(d));
}

template <class S>
Mat<S> VqEncoder<S>::Apply(const RowsRef<S>& x) const {
  // Every layer's output goes into the thread's two buffers (scratch.hpp): only the result is allocated.
  const int width = in_.shape().out, rows = in_.shape().OutLength(static_cast<int>(x.rows()));
  thread_local std::vector<S> h_buffer, a_buffer;
  S* h = Grown(h_buffer, static_cast<size_t>(rows) * width);
  S* a = Grown(a_buffer, static_cast<size_t>(rows) * width);
  int t = in_.ApplyInto(ContiguousData(x), static_cast<int>(x.rows()), 0, h);
  relu_.ApplyInPlace(h, t, width);
  for (int level = 0; level < 2; ++level) {
    t = down_[level].ApplyInto(h, t, 0, a);
    std::swap(h, a);
    for (const auto& block : res_[level]) block.ApplyInPlace(h, t);
  }
  Mat<S> y(out_.shape().OutLength(t), out_.shape().out);
  out_.ApplyInto(h, t, 0, y.data());
  return y;
}

template <class S>
Eigen::Map<const Mat<S>> VqEncoder<S>::ApplyFrom(const RowsRef<S>& x, int unchanged,
                                                 EncoderTrace<S>* trace) const {
  const size_t layers = 2 + 2 + res_[0].size() + res_[1].size();
  std::vector<KeptRows<S>>& out = trace->layers;
  if (out.size() != layers) out.assign(layers, KeptRows<S>());
  size_t i = 0;
  int changed = in_.ApplyFrom(ContiguousData(x), static_cast<int>(x.rows()), unchanged, &out[i]);
  auto relu_rows = out[i].values.middleRows(changed, out[i].rows - changed);
  relu_rows = relu_rows.cwiseMax(S(0));  // relu_, in place
  const auto next = [&](const auto& layer) {
    changed = layer.ApplyFrom(out[i].values.data(), out[i].rows, changed, &out[i + 1]);
    ++i;
  };
  for (int level = 0; level < 2; ++level) {
    next(down_[level]);
    for (const auto& block : res_[level]) next(block);
  }
  next(out_);
  return out[i].Output();
}

template <class S>
double VqEncoder<S>::Flops(int t) const {
  double flops = in_.Flops(t);
  for (int level = 0; level < 2; ++level) {
    flops += down_[level].Flops(t);
    t /= 2;
    for (const auto& block : res_[level]) flops += block.Flops(t);
  }
  return flops + out_.Flops(t);
}

template <class S>
VqDecoder<S>::VqDecoder(ParamArena<S>* arena, const VqConfig& c, int output_dims, Rng& rng) {
  in_ = Conv1d<S>(arena, "dec.in", {c.code_dim, c.width, 3, 1, 1, 1}, rng);
  for (int level = 0; level < 2; ++level) {
    const std::string name = "dec.up" + std::to_string(level);
    res_[level] = MakeResStack(arena, name + ".res", c.width, c.res_depth, c.dilation_growth, rng);
    up_conv_[level] = Conv1d<S>(arena, name + ".conv", {c.width, c.width, 3, 1, 1, 1}, rng);
  }
  post_ = Conv1d<S>(arena, "dec.post", {c.width, c.width, 3, 1, 1, 1}, rng);
  out_ = Conv1d<S>(arena, "dec.out", {c.width, output_dims, 3, 1, 1, 1}, rng);
}

template <class S>
Mat<S> VqDecoder<S>::Forward(const Mat<S>& q) {
  Mat<S> h = relu_in_.Forward(in_.Forward(q));
  for (int level = 0; level < 2; ++level) {
    for (auto& block : res_[level]) h = block.Forward(h);
    h = up_conv_[level].Forward(up_.Forward(h));
  }
  return out_.Forward(relu_post_.Forward(post_.Forward(h)));
}

template <class S>
Mat<S> VqDecoder<S>::Backward(const Mat<S>& dy) {
  Mat<S> d = post_.Backward(relu_post_.Backward(out_.Backward(dy)));
  for (int level = 1; level >= 0; --level) {
    d = up_.Backward(up_conv_[level].Backward(d));
    for (auto it = res_[level].rbegin(); it != res_[level].rend(); ++it) d = it->Backward(d);
  }
  return in_.Backward(relu_in_.Backward(d));
}

template <class S>
Mat<S> VqDecoder<S>::Apply(const Mat<S>& q) const {
  KeptRows<S> y;
  ApplyInto(q.data(), static_cast<int>(q.rows()), &y);
  return std::move(y.values);
}

template <class S>
void VqDecoder<S>::ApplyInto(const S* q, int n, KeptRows<S>* y) const {
  // Every layer's output goes into the thread's two buffers (scratch.hpp).
  const int width = in_.shape().out;
  thread_local std::vector<S> h_buffer, a_buffer;
  S* h = Grown(h_buffer, static_cast<size_t>(4 * n) * width);  // two upsamplings: 4n rows at most
  S* a = Grown(a_buffer, static_cast<size_t>(4 * n) * width);
  int t = in_.ApplyInto(q, n, 0, h);
  relu_in_.ApplyInPlace(h, t, width);
  for (int level = 0; level < 2; ++level) {
    for (const auto& block : res_[level]) block.ApplyInPlace(h, t);
    up_.ApplyInto(h, t, width, a);
    t = up_conv_[level].ApplyInto(a, 2 * t, 0, h);
  }
  t = post_.ApplyInto(h, t, 0, a);
  relu_post_.ApplyInPlace(a, t, width);
  y->Resize(out_.shape().OutLength(t), out_.shape().out);
  out_.ApplyInto(a, t, 0, y->values.data());
}

template <class S>
double VqDecoder<S>::Flops(int n) const {
  double flops = in_.Flops(n);
  for (int level = 0; level < 2; ++level) {
    for (const auto& block : res_[level]) flops += block.Flops(n);
    n *= 2;
    flops += up_conv_[level].Flops(n);
  }
  return flops + post_.Flops(n) + out_.Flops(n);
}

template class VqEncoder<float>;
template class VqEncoder<double>;
template class VqDecoder<float>;
template class VqDecoder<double>;

}  // namespace gazecast::model
