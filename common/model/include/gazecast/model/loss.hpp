// Losses with their gradients: weighted softmax cross-entropy over rows of logits, and smooth-L1.
#pragma once

#include <vector>

#include "gazecast/model/arena.hpp"

namespace gazecast::model {

// Σ_t w_t · (−log softmax(logits_t)[target_t]) / Σ_t w_t. Writes ∂loss/∂logits into *dlogits if given.
template <class S>
S WeightedCrossEntropy(const Mat<S>& logits, const std::vector<int>& targets, const std::vector<S>& weights,
                       Mat<S>* dlogits);

// Mean over all elements of 0.5·d²/β for |d| < β, else |d| − 0.5·β (d = pred − target; the paper's form).
template <class S>
S SmoothL1(const Mat<S>& pred, const Mat<S>& target, S beta, Mat<S>* dpred);

}  // namespace gazecast::model
