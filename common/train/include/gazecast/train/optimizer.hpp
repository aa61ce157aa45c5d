// AdamW (decoupled weight decay) over a whole arena, its learning-rate schedule (linear warm-up, then
// cosine decay to a floor) and global gradient-norm clipping.
#pragma once

#include <vector>

#include "gazecast/model/arena.hpp"

namespace gazecast::train {

struct AdamWOptions {
  double lr = 1e-3;
  double beta1 = 0.9, beta2 = 0.99, eps = 1e-8;
  double weight_decay = 0.0;
  int warmup_steps = 100;
  int total_steps = 1000;
  double final_lr_fraction = 0.1;
};

double ScheduledLearningRate(const AdamWOptions& options, int step);

template <class S>
class AdamW {
 public:
  AdamW(const AdamWOptions& options, size_t size) : options_(options), m_(size, 0.0), v_(size, 0.0) {}
  // One update with the arena's gradients at step `step` (0-based); returns the learning rate used.
  double Update(model::ParamArena<S>* arena, int step);

 private:
  AdamWOptions options_;
  std::vector<double> m_, v_;
};

// Scales the gradients so that their global L2 norm is at most max_norm; returns the norm before.
template <class S>
double ClipGradNorm(model::ParamArena<S>* arena, double max_norm);

}  // namespace gazecast::train
