// The options `gazecast train` and `gazecast eval` share: network sizes, training steps and --quick.
#pragma once

#include <CLI/CLI.hpp>

#include "gazecast/model/config.hpp"
#include "gazecast/train/trainer.hpp"

namespace gazecast::tool {

struct TrainingSetup {
  model::VqConfig* vq;
  model::GeneratorConfig* generator;
  train::TrainOptions* train;
  int* batch;  // sequences per step, of both stages
};

void AddTrainingOptions(CLI::App* app, const TrainingSetup& setup);

// Sizes for tests: tiny networks, a few steps.
struct QuickSizes {
  int width, code_dim, codes, dim, heads, layers, steps, batch, vq_window, warmup_steps;
};
// Applies `quick` to every size the command line did not give.
void ApplyQuick(const CLI::App& app, const QuickSizes& quick, const TrainingSetup& setup);

}  // namespace gazecast::tool
