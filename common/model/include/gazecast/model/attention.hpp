// Causal multi-head self-attention (GPT-2's): qkv = x W_qkvᵀ, per head softmax(q kᵀ/√d_h + causal mask) v,
// then an output projection. Step() appends one position using a key/value cache for decoding.
#pragma once

#include <string>
#include <vector>

#include "gazecast/model/arena.hpp"
#include "gazecast/model/linear.hpp"
#include "gazecast/model/scratch.hpp"

namespace gazecast::model {

template <class S>
struct KvCache {
  Mat<S> k, v;  // (positions so far × D), all heads side by side
  int length = 0;
  void Reset(int capacity, int dim) {
    k.setZero(capacity, dim);
    v.setZero(capacity, dim);
    length = 0;
  }
};

// A step's intermediates, kept between steps so that a step of no more rows than one before allocates
// nothing.
template <class S>
struct AttentionBuffers {
  // The projections of the step's rows; the heads' outputs before the output projection.
  KeptRows<S> qkv, heads;
  RowVec<S> weights;  // one head's softmax weights over the cache
};

template <class S>
class CausalSelfAttention {
 public:
  CausalSelfAttention() = default;
  CausalSelfAttention(ParamArena<S>* arena, const std::string& name, int dim, int heads, Rng& rng,
                      double proj_sd);

  Mat<S> Forward(const Mat<S>& x);
  Mat<S> Backward(const Mat<S>& dy);
  // x: the next rows' positions (one when decoding, the whole prefix when prefilling); their keys and values
  // are appended to the cache and each row attends to the cache and the rows before it.
  Mat<S> Step(const Mat<S>& x, KvCache<S>* cache) const;
  // Step, its intermediates in `buffers` and its output in `out` (≠ x).
  void StepInto(const RowsRef<S>& x, KvCache<S>* cache, AttentionBuffers<S>* buffers, KeptRows<S>* out) const;
  // One new position for each of several sequences: row i of x extends caches[i]. Row i comes out as Step
  // of that row alone on caches[i] computes it, to the bit, once the projections are frozen (their kernel
  // computes each row on its own); several sequences share one pass over the weights. Into `out`, with
  // `buffers` for the intermediates.
  void StepEachInto(const RowsRef<S>& x, const std::vector<KvCache<S>*>& caches, AttentionBuffers<S>* buffers,
                    KeptRows<S>* out) const;

  double Flops(int t) const;

 private:
  // Row `row` of the heads' outputs y: row `row` of qkv's queries against the first `seen` keys and values.
  // `weights` (at least `seen` long) holds one head's softmax weights at a time.
  void Attend(const RowsRef<S>& qkv, int row, const KvCache<S>& cache, int seen, RowVec<S>* weights,
              Eigen::Map<Mat<S>> y) const;

  int dim_ = 0, heads_ = 0;
  Linear<S> qkv_, proj_;
  Mat<S> qkv_out_;
  std::vector<Mat<S>> att_;  // per head, (T × T) softmax weights
  Mat<S> y_;                 // heads' outputs before the projection
};

}  // namespace gazecast::model
