#include "gazecast/model/vqvae.hpp"

#include "gazecast/model/loss.hpp"

namespace gazecast::model {

template <class S>
VqVae<S>::VqVae(const VqConfig& c, int input_dims, int output_dims, uint64_t seed) : config_(c) {
  Rng rng(seed);
  encoder_ = VqEncoder<S>(&arena_, c, input_dims, rng);
  quantizer_ = Quantizer<S>(&arena_, "quantizer", c, rng);
  decoder_ = VqDecoder<S>(&arena_, c, output_dims, rng);
}

template <class S>
VqLoss<S> VqVae<S>::Forward(const Mat<S>& x, const Mat<S>& target) {
  VqLoss<S> loss;
  loss.encoded = encoder_.Forward(x);
  QuantizeResult<S> q = quantizer_.Forward(loss.encoded);
  loss.reconstruction = decoder_.Forward(q.quantized);
  loss.recon = SmoothL1(loss.reconstruction, target, S(config_.recon_beta), &dreconstruction_);
  loss.embedding = q.embedding_loss;
  loss.commitment = q.commitment_loss;
  loss.total = loss.recon + loss.embedding + loss.commitment;
  loss.codes = std::move(q.codes);
  return loss;
}

template <class S>
Mat<S> VqVae<S>::Backward(S loss_scale) {
  const Mat<S> dq = decoder_.Backward(loss_scale * dreconstruction_);
  return encoder_.Backward(quantizer_.Backward(dq, loss_scale));
}

template <class S>
std::vector<int> VqVae<S>::Encode(const RowsRef<S>& x) const {
  return quantizer_.Nearest(encoder_.Apply(x));
}

template <class S>
void VqVae<S>::EncodeFrom(const RowsRef<S>& x, int unchanged, EncoderTrace<S>* trace,
                          std::vector<int>* codes) const {
  quantizer_.NearestInto(encoder_.ApplyFrom(x, unchanged, trace), codes);
}

template <class S>
Mat<S> VqVae<S>::Decode(const std::vector<int>& codes) const {
  KeptRows<S> frames;
  DecodeInto(codes, &frames);
  return std::move(frames.values);
}

template <class S>
void VqVae<S>::DecodeInto(const std::vector<int>& codes, KeptRows<S>* frames) const {
  thread_local std::vector<S> quantized;  // read only in this call
  S* q = Grown(quantized, codes.size() * static_cast<size_t>(quantizer_.dim()));
  quantizer_.LookupInto(codes, q);
  decoder_.ApplyInto(q, static_cast<int>(codes.size()), frames);
}

template class VqVae<float>;
template class VqVae<double>;

}  // namespace gazecast::model
