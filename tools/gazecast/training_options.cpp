#include "training_options.hpp"

namespace gazecast::tool {

void AddTrainingOptions(CLI::App* app, const TrainingSetup& s) {
  app->add_option("--seed", s.train->seed, "training seed")->capture_default_str();
  app->add_option("--vq-steps", s.train->vq_steps, "VQ-VAE steps")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_option("--generator-steps", s.train->generator_steps, "generator steps")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_option("--batch", *s.batch, "sequences per step")
      ->check(CLI::Range(1, 4096))
      ->capture_default_str();
  app->add_option("--width", s.vq->width, "VQ-VAE channels")
      ->check(CLI::Range(4, 4096))
      ->capture_default_str();
  app->add_option("--code-dim", s.vq->code_dim, "code dimension")
      ->check(CLI::Range(2, 4096))
      ->capture_default_str();
  app->add_option("--codes", s.vq->codes, "codebook size")
      ->check(CLI::Range(2, 65536))
      ->capture_default_str();
  app->add_option("--dim", s.generator->dim, "transformer width")
      ->check(CLI::Range(4, 4096))
      ->capture_default_str();
  app->add_option("--layers", s.generator->layers, "transformer blocks")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  app->add_option("--heads", s.generator->heads, "attention heads")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
}

void ApplyQuick(const CLI::App& app, const QuickSizes& q, const TrainingSetup& s) {
  auto unless_given = [&app](const char* option, int* field, int value) {
    if (app.count(option) == 0) *field = value;
  };
  unless_given("--width", &s.vq->width, q.width);
  unless_given("--code-dim", &s.vq->code_dim, q.code_dim);
  unless_given("--codes", &s.vq->codes, q.codes);
  unless_given("--dim", &s.generator->dim, q.dim);
  unless_given("--heads", &s.generator->heads, q.heads);
  unless_given("--layers", &s.generator->layers, q.layers);
  unless_given("--vq-steps", &s.train->vq_steps, q.steps);
  unless_given("--generator-steps", &s.train->generator_steps, q.steps);
  unless_given("--batch", s.batch, q.batch);
  s.vq->res_depth = 1;
  s.train->vq_window = q.vq_window;
  s.train->warmup_steps = q.warmup_steps;
}

}  // namespace gazecast::tool
