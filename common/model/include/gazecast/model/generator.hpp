// The hand-motion generator: a decoder-only pre-LN transformer over [O', f_1 … f_T]; position i predicts
// code s_{i+1}, or End (index K) after the last code. Forward/Backward train it; Begin/Step decode with a
// key/value cache.
#pragma once

#include <vector>

#include "gazecast/model/config.hpp"
#include "gazecast/model/object_encoder.hpp"
#include "gazecast/model/token_fusion.hpp"
#include "gazecast/model/transformer_block.hpp"

namespace gazecast::model {

template <class S>
struct GeneratorInput {
  std::vector<int> codes;  // s_1 … s_T
  Mat<S> gaze;             // (T × 12), normalised
  Mat<S> objects;          // (objects × 12), normalised
};

template <class S>
struct GeneratorGradients {
  Mat<S> gaze, objects;
};

template <class S>
struct DecodeState {
  std::vector<KvCache<S>> caches;
  int position = 0;
  // Kept from step to step, so that a one-token step allocates nothing: the residual stream and the blocks'
  // intermediates of one-token reads (reads of several tokens use the thread's), the last row, its norm
  // and logits.
  Mat<S> stream, last, normed, logits;
  BlockBuffers<S> block;

  // The decoding of `kept` (its caches and position), this state's buffers kept: caches of the same
  // shapes are copied without an allocation.
  void RestoreFrom(const DecodeState& kept) {
    caches = kept.caches;
    position = kept.position;
  }
};

template <class S>
class Generator {
 public:
  Generator(const GeneratorConfig& c, int codes, uint64_t seed);
  Generator(const Generator&) = delete;
  Generator& operator=(const Generator&) = delete;

  // Logits ((T+1) × (K+1)) for the whole sequence, keeping what Backward needs.
  Mat<S> Forward(const GeneratorInput<S>& in);
  GeneratorGradients<S> Backward(const Mat<S>& dlogits);

  // Cached decoding: Begin feeds the object token, Step one code token, Extend several at once; each gives
  // the logits of its last position. Begin writes them to `logits`; Step and Extend return the state's
  // own, valid while the state lives and takes no other step. Begin with codes (gaze_rows: one row each)
  // feeds the object token and them in one pass over the weights; once frozen for inference that is Begin
  // then Extend to the bit.
  DecodeState<S> Begin(const Mat<S>& objects, Mat<S>* logits) const;
  DecodeState<S> Begin(const Mat<S>& objects, const std::vector<int>& codes, const RowsRef<S>& gaze_rows,
                       Mat<S>* logits) const;
  // Begin into `state`, whose caches and buffers keep their storage.
  void BeginInto(const Mat<S>& objects, const std::vector<int>& codes, const RowsRef<S>& gaze_rows,
                 DecodeState<S>* state, Mat<S>* logits) const;
  const Mat<S>& Step(int code, const RowsRef<S>& gaze_row, DecodeState<S>* state) const;
  const Mat<S>& Extend(const std::vector<int>& codes, const RowsRef<S>& gaze_rows,
                       DecodeState<S>* state) const;
  // One Step for each of several decodings in one pass over the weights: code i and gaze row i go to
  // states[i]; row i of the result is that Step's logits, to the bit, once frozen for inference. The result
  // views the calling thread's logits, valid until its next StepEach: copy the rows to keep them (a larger
  // batch reallocates what it views).
  ConstMatMap<S> StepEach(const std::vector<int>& codes, const RowsRef<S>& gaze_rows,
                          const std::vector<DecodeState<S>*>& states) const;

  int end_token() const { return codes_; }
  const GeneratorConfig& config() const { return config_; }
  ParamArena<S>& arena() { return arena_; }
  const ParamArena<S>& arena() const { return arena_; }
  double TokenFlops(int position) const;  // one cached step at `position`

 private:
  const Mat<S>& Head(const RowsRef<S>& tokens, DecodeState<S>* state) const;

  GeneratorConfig config_;
  int codes_;
  ParamArena<S> arena_;
  ObjectEncoder<S> objects_;
  TokenFusion<S> fusion_;
  Embedding<S> position_;
  std::vector<TransformerBlock<S>> blocks_;
  LayerNorm<S> final_norm_;
  Linear<S> head_;
  int length_ = 0;
};

}  // namespace gazecast::model
