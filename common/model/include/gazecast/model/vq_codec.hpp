// The VQ-VAE's convolutional encoder (126 → D_c, 4× down in time) and decoder (D_c → 126, nearest ×2 up
// twice), after T2M-GPT's models/encdec.py.
#pragma once

#include <vector>

#include "gazecast/model/config.hpp"
#include "gazecast/model/resblock.hpp"

namespace gazecast::model {

// Every layer's output for the input an encoder last saw, kept to encode a longer one (VqEncoder::ApplyFrom).
template <class S>
struct EncoderTrace {
  std::vector<KeptRows<S>> layers;
};

template <class S>
class VqEncoder {
 public:
  VqEncoder() = default;
  VqEncoder(ParamArena<S>* arena, const VqConfig& c, int input_dims, Rng& rng);
  Mat<S> Forward(const Mat<S>& x);  // (4n × input_dims) → (n × D_c)
  Mat<S> Backward(const Mat<S>& de);
  Mat<S> Apply(const RowsRef<S>& x) const;
  // Apply(x) from the trace of an input whose first `unchanged` rows were x's (an empty trace: none),
  // recomputing only what sees the other rows; the trace becomes x's. For a causal encoder a longer input
  // costs its new frames alone. With a frozen arena the result is Apply's to the bit.
  // The result is the trace's: valid until the trace changes.
  Eigen::Map<const Mat<S>> ApplyFrom(const RowsRef<S>& x, int unchanged, EncoderTrace<S>* trace) const;
  double Flops(int t) const;

 private:
  Conv1d<S> in_, out_;
  Relu<S> relu_;
  Conv1d<S> down_[2];
  std::vector<ResBlock<S>> res_[2];
};

template <class S>
class VqDecoder {
 public:
  VqDecoder() = default;
  VqDecoder(ParamArena<S>* arena, const VqConfig& c, int output_dims, Rng& rng);
  Mat<S> Forward(const Mat<S>& q);  // (n × D_c) → (4n × output_dims)
  Mat<S> Backward(const Mat<S>& dy);
  Mat<S> Apply(const Mat<S>& q) const;
  void ApplyInto(const S* q, int n, KeptRows<S>* y) const;  // the n rows at q decoded into y
  double Flops(int n) const;

 private:
  Conv1d<S> in_, post_, out_;
  Relu<S> relu_in_, relu_post_;
  std::vector<ResBlock<S>> res_[2];
  Upsample2<S> up_;
  Conv1d<S> up_conv_[2];
};

}  // namespace gazecast::model
