#include "gazecast/train/optimizer.hpp"

#include <algorithm>
#include <cmath>

namespace gazecast::train {

using namespace model;

double ScheduledLearningRate(const AdamWOptions& o, int step) {
  if (step < o.warmup_steps) return o.lr * (step + 1) / o.warmup_steps;
  const double progress =
      std::min(1.0, static_cast<double>(step - o.warmup_steps) / std::max(1, o.total_steps - o.warmup_steps));
  const double cosine = 0.5 * (1.0 + std::cos(M_PI * progress));
  return o.lr * (o.final_lr_fraction + (1.0 - o.final_lr_fraction) * cosine);
}

template <class S>
double AdamW<S>::Update(ParamArena<S>* arena, int step) {
  const double lr = ScheduledLearningRate(options_, step);
  const double c1 = 1.0 - std::pow(options_.beta1, step + 1);
  const double c2 = 1.0 - std::pow(options_.beta2, step + 1);
  auto& w = arena->values();
  const auto& g = arena->grads();
  for (const auto& p : arena->params()) {
    const double decay = p.decay ? options_.weight_decay : 0.0;
    for (size_t i = p.offset; i < p.offset + p.size; ++i) {
      m_[i] = options_.beta1 * m_[i] + (1 - options_.beta1) * g[i];
      v_[i] = options_.beta2 * v_[i] + (1 - options_.beta2) * g[i] * g[i];
      const double update = (m_[i] / c1) / (std::sqrt(v_[i] / c2) + options_.eps);
      w[i] = static_cast<S>(w[i] - lr * (update + decay * w[i]));
    }
  }
  return lr;
}

template <class S>
double ClipGradNorm(ParamArena<S>* arena, double max_norm) {
  double sq = 0;
  for (S v : arena->grads()) sq += static_cast<double>(v) * v;
  const double norm = std::sqrt(sq);
  if (norm > max_norm && norm > 0)
    for (S& v : arena->grads()) v = static_cast<S>(v * (max_norm / norm));
  return norm;
}

template class AdamW<float>;
template class AdamW<double>;
template double ClipGradNorm(ParamArena<float>*, double);
template double ClipGradNorm(ParamArena<double>*, double);

}  // namespace gazecast::train
