// Training of the two stages as library calls (the `gazecast train` command and the evaluation use them):
// the VQ-VAE on random windows, then the generator on code sequences of the frozen VQ-VAE with held gaze
// after a random cut. Every sample is drawn from an augmented copy of a training trial (augment.hpp) and cut
// and tokenised by the model's input pipeline, the one the server uses. Deterministic for a seed.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "gazecast/core/progress.hpp"
#include "gazecast/model/forecast_model.hpp"
#include "gazecast/train/augment.hpp"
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
  int late_start_frames = 4;  // generator sequences start from lead_frames before onset to this many after
  int goal_steps = 4000;      // the goal network (goal_trainer.hpp)
  int goal_batch = 64;
  int goal_hidden = 128;
  double goal_lr = 1e-3;
  AugmentOptions augment;
  int log_every = 100;
  Progress* progress = nullptr;  // step counts and loss lines go here; nullptr: quiet
};

// Fits the normalisation statistics on the training trials' canonical windows.
void FitNormalizer(model::ForecastModel* model, const std::vector<PreparedTrial>& train);

// Each returns the stage's metrics (losses, code usage, throughput); `held_out` may be empty.
nlohmann::json TrainVqVae(model::ForecastModel* model, const std::vector<PreparedTrial>& train,
                          const TrainOptions& options);
nlohmann::json TrainGenerator(model::ForecastModel* model, const std::vector<PreparedTrial>& train,
                              const std::vector<PreparedTrial>& held_out, const TrainOptions& options);

// Teacher-forced generator loss and token accuracy on held-out sequences that start at the detected onset,
// averaged over the sequences that fit the position table (held_out_sequences says how many).
nlohmann::json HeldOutGeneratorLoss(model::ForecastModel* model, const std::vector<PreparedTrial>& held_out);

// Code usage of the VQ-VAE over the trials from their onset: perplexity and dead codes.
nlohmann::json MeasureCodebook(const model::ForecastModel& model, const std::vector<PreparedTrial>& trials);

}  // namespace gazecast::train
