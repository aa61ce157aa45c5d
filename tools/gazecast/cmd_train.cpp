#include <chrono>
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "gazecast/core/progress.hpp"
#include "gazecast/eval/held_out.hpp"
#include "gazecast/model/model_file.hpp"
#include "gazecast/train/trainer.hpp"
#include "model_data.hpp"
#include "training_options.hpp"

namespace gazecast::tool {

namespace {

struct TrainArgs {
  std::string out, data, stage = "all", init, fusion = "linear";
  int subjects = 15, held_out = 3, train_subjects = 0, batch = 16;
  long synth_seed = 1;
  bool quick = false, no_ema = false;
  model::VqConfig vq;
  model::GeneratorConfig generator;
  train::TrainOptions train;
};

TrainingSetup Setup(TrainArgs* a) {
  return {&a->vq, &a->generator, &a->train, &a->batch};
}

void PrintHeldOut(const eval::HeldOutMetrics& m) {
  std::printf("held-out subjects: %d trials\n", m.trials);
  std::printf("  VQ-VAE reconstruction palm error  %.4f m\n", m.recon_palm_error);
  for (const auto& [n, v] : m.learned) {
    const auto& cv = m.constant_velocity.at(n);
    std::printf(
        "  %2d input frames (%d trials): end-pose error %.4f m, average %.4f m"
        "   [constant velocity %.4f / %.4f]\n",
        n, v.trials, v.end_pose_error, v.average_error, cv.end_pose_error, cv.average_error);
  }
}

int Train(TrainArgs a) {
  if (a.stage == "generator" && a.init.empty())
    throw std::invalid_argument("--stage generator needs --init MODEL");
  a.vq.ema = !a.no_ema;
  a.generator.fusion = model::ParseFusion(a.fusion);
  a.train.vq_batch = a.train.generator_batch = a.batch;

  Progress progress(stderr, "train",
                    {{"vqvae", a.stage == "generator" ? 0.0 : a.train.vq_steps},
                     {"generator", a.stage == "vqvae" ? 0.0 : a.train.generator_steps}});
  a.train.progress = &progress;
  const auto start = std::chrono::steady_clock::now();
  const SubjectSplit split = LoadSplit(a.data, a.subjects, a.synth_seed, a.held_out, a.train_subjects);
  const auto train = train::PrepareTrials(split.train);
  const auto held_out = train::PrepareTrials(split.held_out);
  std::fprintf(stderr, "training on %zu trials, %zu held out\n", train.size(), held_out.size());

  std::unique_ptr<model::ForecastModel> m;
  if (a.stage == "generator") {
    m = model::LoadModel(a.init);
    m->generator =
        std::move(model::ForecastModel::Create(m->vq_config, a.generator, a.train.seed)->generator);
    m->generator_config = a.generator;
  } else {
    m = model::ForecastModel::Create(a.vq, a.generator, a.train.seed);
    train::FitNormalizer(m.get(), train);
  }
  nlohmann::json metrics = a.stage == "generator" ? m->metrics : nlohmann::json::object();
  if (a.stage != "generator") metrics["vqvae"] = train::TrainVqVae(m.get(), train, a.train);
  if (a.stage != "vqvae") metrics["generator"] = train::TrainGenerator(m.get(), train, held_out, a.train);
  metrics["codebook_held_out"] = train::MeasureCodebook(*m, held_out);
  const eval::HeldOutMetrics eval = eval::EvaluateHeldOut(*m, split.held_out, {8, 44});
  metrics["held_out"] = eval::ToJson(eval);
  metrics["train_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  m->metrics = metrics;
  m->data = split.description;
  m->data["train_seed"] = a.train.seed;
  m->id =
      "gazecast-" + std::string(model::ToString(a.generator.fusion)) + "-seed" + std::to_string(a.train.seed);
  model::SaveModel(*m, a.out);

  PrintHeldOut(eval);
  const auto& cb = metrics["codebook_held_out"];
  std::printf("  codebook on held-out trials: perplexity %.1f of %d codes, %d unused\n",
              cb["perplexity"].get<double>(), cb["codes"].get<int>(), cb["dead_codes"].get<int>());
  std::printf("wrote %s (%.0f s)\n", a.out.c_str(), metrics["train_seconds"].get<double>());
  return 0;
}

}  // namespace

Command AddTrain(CLI::App& tool) {
  auto a = std::make_shared<TrainArgs>();
  CLI::App* app = tool.add_subcommand(
      "train",
      "Trains the hand-motion VQ-VAE, then the gaze-fused transformer on its codes (or one stage: the "
      "generator stage takes the VQ-VAE of --init), on a data set folder or on synthetic subjects made in "
      "memory. The last --held-out subjects are kept out of training and measured at the end. Progress goes "
      "to stderr; same seed, same model.");
  app->add_option("--out", a->out, "the model file to write")->required();
  app->add_option("--data", a->data, "a data set folder (default: synthetic subjects)")
      ->check(CLI::ExistingDirectory);
  app->add_option("--subjects", a->subjects, "synthetic subjects")
      ->check(CLI::Range(2, 99))
      ->capture_default_str();
  app->add_option("--synth-seed", a->synth_seed, "seed of the synthetic subjects")->capture_default_str();
  app->add_option("--held-out", a->held_out, "subjects kept out of training, the last in name order")
      ->check(CLI::Range(1, 98))
      ->capture_default_str();
  app->add_option("--train-subjects", a->train_subjects,
                  "more synthetic subjects of the same seed (S16, S17, ...) for training only")
      ->check(CLI::Range(0, 900))
      ->capture_default_str();
  app->add_option("--stage", a->stage, "what to train")
      ->check(CLI::IsMember({"all", "vqvae", "generator"}))
      ->capture_default_str();
  app->add_option("--init", a->init, "the model whose VQ-VAE the generator stage keeps")
      ->check(CLI::ExistingFile);
  AddTrainingOptions(app, Setup(a.get()));
  app->add_flag("--quick", a->quick, "a tiny model and a few steps, for tests");
  app->add_option("--fusion", a->fusion, "how gaze joins the code tokens")
      ->check(CLI::IsMember({"linear", "conv", "sum", "none"}))
      ->capture_default_str();
  app->add_option("--weight-decay", a->train.weight_decay, "generator AdamW weight decay")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app->add_option("--generator-lr", a->train.generator_lr, "generator learning rate")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_flag("--no-ema", a->no_ema, "learn the codebook by its embedding loss instead of EMA updates");
  return {app, [a, app](const std::string&) {
            if (a->quick) {  // seconds, not minutes
              ApplyQuick(*app, {32, 16, 32, 32, 2, 1, 40, 4, 32, 5, 8}, Setup(a.get()));
              if (app->count("--subjects") == 0) a->subjects = 3;
              if (app->count("--held-out") == 0) a->held_out = 1;
              a->train.log_every = 10;
            }
            return Train(*a);
          }};
}

}  // namespace gazecast::tool
