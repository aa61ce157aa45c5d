// The hand-motion VQ-VAE: encoder, quantiser, decoder, with its loss
// L = smooth-L1(recon) + embedding + γ·commitment on normalised poses.
#pragma once

#include <vector>

#include "gazecast/model/quantizer.hpp"
#include "gazecast/model/vq_codec.hpp"

namespace gazecast::model {

template <class S>
struct VqLoss {
  S total = 0, recon = 0, embedding = 0, commitment = 0;
  std::vector<int> codes;
  Mat<S> encoded;  // encoder output, kept for the EMA update
  Mat<S> reconstruction;
};

template <class S>
class VqVae {
 public:
  // The encoder reads input_dims channels a frame, the decoder writes output_dims.
  VqVae(const VqConfig& c, int input_dims, int output_dims, uint64_t seed);
  VqVae(const VqVae&) = delete;
  VqVae& operator=(const VqVae&) = delete;

  // Forward on one sequence (4n × input_dims) and its reconstruction target (4n × output_dims), keeping the
  // caches the backward needs.
  VqLoss<S> Forward(const Mat<S>& x, const Mat<S>& target);
  // Backward of loss_scale · L of the last Forward; accumulates into the arena's gradients and returns the
  // gradient with respect to x.
  Mat<S> Backward(S loss_scale);

  std::vector<int> Encode(const RowsRef<S>& x) const;  // 4n frames → n codes
  // Encode into `codes` through VqEncoder::ApplyFrom: the trace of an input whose first `unchanged` rows
  // were x's.
  void EncodeFrom(const RowsRef<S>& x, int unchanged, EncoderTrace<S>* trace, std::vector<int>* codes) const;
  Mat<S> Decode(const std::vector<int>& codes) const;
  void DecodeInto(const std::vector<int>& codes, KeptRows<S>* frames) const;

  ParamArena<S>& arena() { return arena_; }
  const ParamArena<S>& arena() const { return arena_; }
  Quantizer<S>& quantizer() { return quantizer_; }
  VqEncoder<S>& encoder() { return encoder_; }
  const VqConfig& config() const { return config_; }
  double DecodeFlops(int codes) const { return decoder_.Flops(codes); }
  double EncodeFlops(int frames) const { return encoder_.Flops(frames); }

 private:
  VqConfig config_;
  ParamArena<S> arena_;
  VqEncoder<S> encoder_;
  Quantizer<S> quantizer_;
  VqDecoder<S> decoder_;
  Mat<S> dreconstruction_;
};

}  // namespace gazecast::model
