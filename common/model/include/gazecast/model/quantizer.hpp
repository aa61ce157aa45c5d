// The codebook (K × D_c) and nearest-code quantisation with the straight-through gradient
// (after T2M-GPT's models/quantize_cnn.py). Two ways to learn the codebook: the paper's embedding loss
// ‖sg[e] − q‖², or an exponential moving average of the assigned encoder outputs with dead codes reset to
// random encoder outputs (QuantizeEMAReset). The commitment loss γ‖e − sg[q]‖² trains the encoder in both.
#pragma once

#include <string>
#include <vector>

#include "gazecast/model/arena.hpp"
#include "gazecast/model/config.hpp"

namespace gazecast::model {

template <class S>
struct QuantizeResult {
  Mat<S> quantized;  // what the decoder sees: e + sg[q − e], valued q
  std::vector<int> codes;
  S embedding_loss = 0;   // mean over rows of ‖sg[e] − q‖² (0 with EMA)
  S commitment_loss = 0;  // mean over rows of γ‖e − sg[q]‖²
};

template <class S>
class Quantizer {
 public:
  Quantizer() = default;
  Quantizer(ParamArena<S>* arena, const std::string& name, const VqConfig& c, Rng& rng);

  QuantizeResult<S> Forward(const Mat<S>& e);
  // Gradient of (recon through the decoder input + embedding + commitment losses) w.r.t. e, given the
  // gradient reaching the quantised output; adds the codebook's gradient (embedding-loss mode) to the arena.
  Mat<S> Backward(const Mat<S>& dquantized, S scale);

  std::vector<int> Nearest(const Eigen::Ref<const Mat<S>>& e) const;
  void NearestInto(const Eigen::Ref<const Mat<S>>& e, std::vector<int>* codes) const;  // keeps its capacity
  Mat<S> Lookup(const std::vector<int>& codes) const;
  void LookupInto(const std::vector<int>& codes, S* q) const;  // the codes' rows, one after another

  // EMA mode: move every code towards the mean of the rows assigned to it over a batch; codes with no use
  // are replaced by random rows of `encoded`.
  void EmaUpdate(const Mat<S>& encoded, const std::vector<int>& codes, Rng& rng);
  void InitFrom(const Mat<S>& encoded, Rng& rng);  // codes set to random encoder outputs

  // For gradient checks: from now on the stop-gradient operands keep the values of the last Forward, so
  // the loss becomes a smooth function whose true gradient is the straight-through one.
  void FreezeStopGradients() { frozen_ = true; }

  int codes() const { return k_; }
  int dim() const { return d_; }

 private:
  ParamArena<S>* arena_ = nullptr;
  size_t w_ = 0;
  int k_ = 0, d_ = 0;
  VqConfig config_;
  bool frozen_ = false;
  Mat<S> sg_e_, sg_q_;  // stop-gradient operands of the last (or frozen) forward
  Mat<S> e_;
  std::vector<int> codes_;
  Vec<double> ema_count_;
  Mat<double> ema_sum_;
};

// exp(entropy) of the code histogram, and how many codes were never used.
struct CodeUsage {
  double perplexity = 0;
  int dead = 0;
};
CodeUsage MeasureCodeUsage(const std::vector<int>& counts);

}  // namespace gazecast::model
