// Training of the two stages as library calls (the `gazecast train` command and the evaluation use them):
// the VQ-VAE on random windows of normalised poses, then the generator on code sequences of the frozen
// VQ-VAE with held gaze after a random cut. Deterministic for a seed.
#pragma once

#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <vector>

#include "gazecast/core/progress.hpp"
#include "gazecast/model/forecast_model.hpp"
#include "gazecast/train/training_data.hpp"

namespace gazecast::train {

struct TrainOptions {
  uint64_t seed = 1;
  int vq_steps = 3000;
  int vq_batch = 16;
  int vq_window = 64;  // frames, a multiple of 4
  double vq_lr = 2e-3;
  int generator_steps = 3000;
  int generator_batch = 16;
  double generator_lr = 1e-3;
  double weight_decay = 0.01;
  int warmup_steps = 200;
  double clip_norm = 1.0;
  int start_offset_step = 2;  // generator sequences start 0, 2, 4, … lead_frames before onset
  int log_every = 100;
  Progress* progress = nullptr;  // step counts and loss lines go here; nullptr: quiet
};

// Fits the normalisation statistics on the training trials.
void FitNormalizer(model::ForecastModel* model, const std::vector<PreparedTrial>& train);

// Each returns the stage's metrics (losses, code usage, throughput); `held_out` may be empty.
nlohmann::json TrainVqVae(model::ForecastModel* model, const std::vector<PreparedTrial>& train,
                          const TrainOptions& options);
nlohmann::json TrainGenerator(model::ForecastModel* model, const std::vector<PreparedTrial>& train,
                              const std::vector<PreparedTrial>& held_out, const TrainOptions& options);

// Teacher-forced generator loss and token accuracy on held-out sequences that start lead_frames before onset,
// averaged over the sequences that fit the position table (held_out_sequences says how many).
nlohmann::json HeldOutGeneratorLoss(model::ForecastModel* model, const std::vector<PreparedTrial>& held_out);

// Code usage of the VQ-VAE over whole trials: perplexity and dead codes.
nlohmann::json MeasureCodebook(const model::ForecastModel& model, const std::vector<PreparedTrial>& trials);

}  // namespace gazecast::train
