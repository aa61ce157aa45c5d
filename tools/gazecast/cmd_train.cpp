#include <chrono>
#include <cstdio>

#include "commands.hpp"
#include "gazecast/cli_args.hpp"
#include "gazecast/model/evaluate.hpp"
#include "gazecast/model/model_file.hpp"
#include "gazecast/model/trainer.hpp"
#include "model_data.hpp"

namespace gazecast::cli {

namespace {

constexpr const char* kUsage =
    "usage: gazecast train --out MODEL [--data DIR | --subjects N --synth-seed N] [--held-out N]\n"
    "                      [--stage all|vqvae|generator] [--init MODEL] [--seed N] [--quick]\n"
    "                      [--vq-steps N] [--generator-steps N] [--batch N] [--fusion linear|conv|sum|none]\n"
    "                      [--width N] [--code-dim N] [--codes N] [--dim N] [--layers N] [--heads N]\n"
    "                      [--train-subjects N] [--weight-decay X] [--generator-lr X] [--no-ema]\n"
    "Trains the hand-motion VQ-VAE, then the gaze-fused transformer on its codes (or one stage: the\n"
    "generator stage takes the VQ-VAE of --init), on a data set folder or on synthetic subjects made in\n"
    "memory (default 15 subjects, seed 1). The last --held-out subjects (default 3) are kept out of\n"
    "training and measured at the end. --train-subjects N adds N more synthetic subjects of the same seed\n"
    "(S16, S17, …) to training only. Progress goes to stderr; same seed, same model.\n";

void PrintHeldOut(const model::HeldOutMetrics& m) {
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

}  // namespace

int RunTrain(int argc, char** argv) {
  const Args args(
      argc, argv,
      {"out", "data", "subjects", "synth-seed", "held-out", "stage", "init", "seed", "vq-steps",
       "generator-steps", "batch", "fusion", "width", "code-dim", "codes", "dim", "layers", "heads",
       "train-subjects", "weight-decay", "generator-lr"},
      {"help", "quick", "no-ema"});
  if (args.Has("help")) {
    std::printf("%s", kUsage);
    return 0;
  }
  const bool quick = args.Has("quick");
  const std::string out = args.Require("out");
  const std::string stage = args.Get("stage", "all");
  if (stage != "all" && stage != "vqvae" && stage != "generator")
    throw std::invalid_argument("--stage must be all, vqvae or generator");

  model::TrainOptions options;
  options.seed = static_cast<uint64_t>(args.GetInt("seed", 1));
  model::VqConfig vq;
  model::GeneratorConfig gen;
  if (quick) {  // a model small enough for tests: seconds, not minutes
    vq.width = 32, vq.code_dim = 16, vq.codes = 32, vq.res_depth = 1;
    gen.dim = 32, gen.heads = 2, gen.layers = 1;
    options.vq_steps = options.generator_steps = 40;
    options.vq_batch = options.generator_batch = 4;
    options.vq_window = 32;
    options.warmup_steps = 5;
    options.start_offset_step = 8;
    options.log_every = 10;
  }
  vq.width = static_cast<int>(args.GetInt("width", vq.width));
  vq.code_dim = static_cast<int>(args.GetInt("code-dim", vq.code_dim));
  vq.codes = static_cast<int>(args.GetInt("codes", vq.codes));
  vq.ema = !args.Has("no-ema");
  gen.dim = static_cast<int>(args.GetInt("dim", gen.dim));
  gen.layers = static_cast<int>(args.GetInt("layers", gen.layers));
  gen.heads = static_cast<int>(args.GetInt("heads", gen.heads));
  gen.fusion = model::ParseFusion(args.Get("fusion", "linear"));
  options.vq_steps = static_cast<int>(args.GetInt("vq-steps", options.vq_steps));
  options.generator_steps = static_cast<int>(args.GetInt("generator-steps", options.generator_steps));
  options.vq_batch = options.generator_batch = static_cast<int>(args.GetInt("batch", options.vq_batch));
  if (args.Has("weight-decay")) options.weight_decay = std::stod(args.Get("weight-decay", ""));
  if (args.Has("generator-lr")) options.generator_lr = std::stod(args.Get("generator-lr", ""));

  const auto start = std::chrono::steady_clock::now();
  const SubjectSplit split =
      LoadSplit(args.Get("data", ""), static_cast<int>(args.GetInt("subjects", quick ? 3 : 15)),
                args.GetInt("synth-seed", 1), static_cast<int>(args.GetInt("held-out", quick ? 1 : 3)),
                static_cast<int>(args.GetInt("train-subjects", 0)));
  const auto train = model::PrepareTrials(split.train);
  const auto held_out = model::PrepareTrials(split.held_out);
  std::fprintf(stderr, "training on %zu trials, %zu held out\n", train.size(), held_out.size());

  std::unique_ptr<model::ForecastModel> m;
  if (stage == "generator") {
    m = model::LoadModel(args.Require("init"));
    const model::VqConfig kept = m->vq_config;
    auto fresh = model::ForecastModel::Create(kept, gen, options.seed);
    m->generator = std::move(fresh->generator);
    m->generator_config = gen;
  } else {
    m = model::ForecastModel::Create(vq, gen, options.seed);
    model::FitNormalizer(m.get(), train);
  }
  nlohmann::json metrics = stage == "generator" ? m->metrics : nlohmann::json::object();
  if (stage != "generator") metrics["vqvae"] = model::TrainVqVae(m.get(), train, options);
  if (stage != "vqvae") metrics["generator"] = model::TrainGenerator(m.get(), train, held_out, options);
  metrics["codebook_held_out"] = model::MeasureCodebook(*m, held_out);
  const model::HeldOutMetrics eval = model::EvaluateHeldOut(*m, split.held_out, {8, 44});
  metrics["held_out"] = model::ToJson(eval);
  metrics["train_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  m->metrics = metrics;
  m->data = split.description;
  m->data["train_seed"] = options.seed;
  m->id = "gazecast-" + std::string(model::ToString(gen.fusion)) + "-seed" + std::to_string(options.seed);
  model::SaveModel(*m, out);

  PrintHeldOut(eval);
  const auto& cb = metrics["codebook_held_out"];
  std::printf("  codebook on held-out trials: perplexity %.1f of %d codes, %d unused\n",
              cb["perplexity"].get<double>(), cb["codes"].get<int>(), cb["dead_codes"].get<int>());
  std::printf("wrote %s (%.0f s)\n", out.c_str(), metrics["train_seconds"].get<double>());
  return 0;
}

}  // namespace gazecast::cli
