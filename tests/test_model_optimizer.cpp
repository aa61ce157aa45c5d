#include <gtest/gtest.h>

#include "gazecast/train/optimizer.hpp"

namespace gazecast::train {
namespace {

using namespace model;

TEST(ModelOptimizer, ScheduleWarmsUpThenDecaysToFloor) {
  AdamWOptions o;
  o.lr = 1e-3, o.warmup_steps = 10, o.total_steps = 110, o.final_lr_fraction = 0.1;
  EXPECT_NEAR(ScheduledLearningRate(o, 0), 1e-4, 1e-12);
  EXPECT_NEAR(ScheduledLearningRate(o, 9), 1e-3, 1e-12);
  EXPECT_NEAR(ScheduledLearningRate(o, 60), 0.55e-3, 1e-12);
  EXPECT_NEAR(ScheduledLearningRate(o, 110), 1e-4, 1e-12);
  EXPECT_NEAR(ScheduledLearningRate(o, 500), 1e-4, 1e-12);
}

TEST(ModelOptimizer, AdamWMinimisesAQuadraticAndDecaysOnlyMatrices) {
  ParamArena<double> arena;
  const size_t w = arena.Add("w", {3}, true);
  const size_t b = arena.Add("b", {1}, false);
  AdamWOptions o;
  o.lr = 0.05, o.warmup_steps = 1, o.total_steps = 2000, o.weight_decay = 0.0;
  AdamW<double> adam(o, arena.size());
  const double target[4] = {1.0, -2.0, 0.5, 3.0};
  for (int step = 0; step < 2000; ++step) {
    for (int i = 0; i < 4; ++i) arena.grads()[i] = 2 * (arena.values()[i] - target[i]);
    adam.Update(&arena, step);
  }
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(arena.values()[i], target[i], 1e-3);

  // With zero gradients, decoupled decay shrinks w by lr·λ per step and leaves the bias alone.
  o.weight_decay = 0.5, o.lr = 0.01, o.warmup_steps = 1, o.total_steps = 1, o.final_lr_fraction = 1.0;
  AdamW<double> decay(o, arena.size());
  arena.ZeroGrad();
  const double w0 = arena.Value(w)[0], b0 = arena.Value(b)[0];
  decay.Update(&arena, 0);
  EXPECT_NEAR(arena.Value(w)[0], w0 * (1 - 0.01 * 0.5), 1e-12);
  EXPECT_EQ(arena.Value(b)[0], b0);
}

TEST(ModelOptimizer, ClipGradNorm) {
  ParamArena<float> arena;
  arena.Add("g", {2}, true);
  arena.grads() = {3.0f, 4.0f};
  EXPECT_NEAR(ClipGradNorm(&arena, 1.0), 5.0, 1e-6);
  EXPECT_NEAR(arena.grads()[0], 0.6f, 1e-6);
  EXPECT_NEAR(arena.grads()[1], 0.8f, 1e-6);
  EXPECT_NEAR(ClipGradNorm(&arena, 10.0), 1.0, 1e-6);
  EXPECT_NEAR(arena.grads()[1], 0.8f, 1e-6);
}

}  // namespace
}  // namespace gazecast::train
