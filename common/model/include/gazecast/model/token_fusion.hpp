// The input token of each later position: the code embedding of s_t fused with the gaze feature of its 4
// frames, in one of the paper's variants (DESIGN.md):
//   linear: ReLU(Linear([e; g']))      conv: a·e + b·g' + c (1×1 conv across the two stacked channels)
//   sum:    e + g'                     none: e
// where e is the code embedding and g' = Linear(gaze) expands the 12 gaze numbers to D_x.
#pragma once

#include <string>
#include <vector>

#include "gazecast/model/config.hpp"
#include "gazecast/model/embedding.hpp"
#include "gazecast/model/layers.hpp"
#include "gazecast/model/linear.hpp"
#include "gazecast/model/scratch.hpp"

namespace gazecast::model {

template <class S>
class TokenFusion {
 public:
  TokenFusion() = default;
  TokenFusion(ParamArena<S>* arena, Fusion fusion, int codes, int dim, Rng& rng);

  Mat<S> Forward(const std::vector<int>& codes, const Mat<S>& gaze);  // gaze (T × 12) → (T × D_x)
  Mat<S> Backward(const Mat<S>& dy);                                  // → gradient w.r.t. gaze
  Mat<S> Apply(const std::vector<int>& codes, const Mat<S>& gaze) const;
  // Apply into `tokens`, which allocate nothing once they have held as many rows.
  void ApplyInto(const std::vector<int>& codes, const RowsRef<S>& gaze, KeptRows<S>* tokens) const;
  double Flops(int t) const;

 private:
  ParamArena<S>* arena_ = nullptr;
  Fusion fusion_ = Fusion::kLinear;
  int dim_ = 0;
  Embedding<S> code_;
  Linear<S> gaze_, mix_;
  Relu<S> relu_;
  size_t conv_ = 0;  // conv variant: the 1×1 kernel (a, b) and its bias c
  Mat<S> e_, g_;
};

}  // namespace gazecast::model
