#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>

#include "commands.hpp"
#include "gazecast/core/progress.hpp"
#include "gazecast/eval/model_evaluation.hpp"
#include "gazecast/eval/serving_fit.hpp"
#include "gazecast/model/model_file.hpp"
#include "gazecast/train/goal_trainer.hpp"
#include "gazecast/train/trainer.hpp"
#include "model_data.hpp"
#include "training_options.hpp"

namespace gazecast::tool {

namespace {

struct TrainArgs {
  std::string out, stage = "all", init, fusion = "linear";
  DataSource source;
  int held_out = 3, validation = 2, batch = 16;
  bool no_augment = false;
  bool quick = false, no_ema = false;
  model::VqConfig vq;
  model::GeneratorConfig generator;
  train::TrainOptions train;
  eval::ServingFitOptions serving_fit;
};

TrainingSetup Setup(TrainArgs* a) {
  return {&a->vq, &a->generator, &a->train, &a->batch};
}

void PrintHeldOut(const eval::ModelEvaluation& e) {
  std::printf("held-out subjects: %d trials (%d without a detected reach)\n", e.trials,
              e.trials_without_reach);
  std::printf("  VQ-VAE reconstruction palm error  %.4f m\n", e.reconstruction_palm_error);
  std::printf(
      "  end-pose / average error (m)      served           learned          const. velocity  gaze reach\n");
  for (const auto& [n, served] : e.methods.at("served")) {
    std::printf("  %2d input frames (%3d trials)    ", n, served.trials);
    for (const auto& method : eval::kServingMethods) {
      const auto& v = e.methods.at(method).at(n);
      std::printf(" %.3f / %.3f  ", v.end_pose, v.average);
    }
    std::printf("\n");
  }
  std::printf("  served target: right in %.0f %% of forecasts, mean probability %.2f, ECE %.3f\n",
              100 * e.calibration.all.accuracy, e.calibration.all.mean_probability,
              e.calibration.all.expected_calibration_error);
}

int Train(TrainArgs a) {
  auto trains = [&a](const char* stage) { return a.stage == "all" || a.stage == stage; };
  if (a.stage != "all" && a.stage != "vqvae" && a.init.empty())
    throw std::invalid_argument("--stage " + a.stage + " needs --init MODEL");
  a.vq.ema = !a.no_ema;
  a.generator.fusion = model::ParseFusion(a.fusion);
  a.train.vq_batch = a.train.generator_batch = a.batch;

  Progress progress(stderr, "train",
                    {{"vqvae", trains("vqvae") ? a.train.vq_steps : 0.0},
                     {"generator", trains("generator") ? a.train.generator_steps : 0.0},
                     {"goal", trains("goal") ? a.train.goal_steps : 0.0}});
  a.train.progress = &progress;
  const auto start = std::chrono::steady_clock::now();
  if (a.no_augment) a.train.augment.SetAll(false);
  const SubjectSplit split = LoadSplit(a.source.data_dir, a.source.subjects, a.source.synth_seed, a.held_out,
                                       a.source.extra_train_subjects, a.validation);
  const OnsetConfig onset;
  int without_reach = 0;
  const auto train = train::PrepareTrials(split.train, onset, &without_reach);
  const auto held_out = train::PrepareTrials(split.held_out, onset);
  if (train.empty()) throw std::invalid_argument("no training trial has a reach the onset tracker finds");
  std::fprintf(
      stderr, "training on %zu trials (%d without a detected reach left out), %zu validation, %zu held out\n",
      train.size(), without_reach, split.validation.size(), split.held_out.size());

  const double frame_rate = train::CommonFrameRate(split.train);
  if (!split.validation.empty() && !SameFrameRate(train::CommonFrameRate(split.validation), frame_rate))
    throw std::invalid_argument("the validation trials' frame rate (" +
                                std::to_string(train::CommonFrameRate(split.validation)) +
                                " Hz) is not the training trials' (" + std::to_string(frame_rate) + " Hz)");
  std::unique_ptr<model::ForecastModel> m;
  if (a.stage != "all" && a.stage != "vqvae") {
    m = model::LoadModel(a.init);
    if (!SameFrameRate(m->frame_rate, frame_rate))
      throw std::invalid_argument(a.init + " was trained at " + std::to_string(m->frame_rate) +
                                  " Hz, these trials are at " + std::to_string(frame_rate) + " Hz");
    if (a.stage == "generator") {
      m->generator =
          std::move(model::ForecastModel::Create(m->vq_config, a.generator, a.train.seed)->generator);
      m->generator_config = a.generator;
    }
  } else {
    m = model::ForecastModel::Create(a.vq, a.generator, a.train.seed);
    m->frame_rate = frame_rate;
    train::FitNormalizer(m.get(), train);
  }
  nlohmann::json metrics = a.stage == "all" ? nlohmann::json::object() : m->metrics;
  if (trains("vqvae")) metrics["vqvae"] = train::TrainVqVae(m.get(), train, a.train);
  if (trains("generator")) metrics["generator"] = train::TrainGenerator(m.get(), train, held_out, a.train);
  if (trains("goal")) metrics["goal"] = train::TrainGoalNet(m.get(), train, held_out, a.train);
  if (a.stage != "serving") metrics["augment"] = train::ToJson(a.train.augment);
  metrics["codebook_held_out"] = train::MeasureCodebook(*m, held_out);
  if (!split.validation.empty()) {
    progress.Line("fitting the served blend on " + std::to_string(split.validation.size()) +
                  " validation trials");
    m->serving = eval::FitServing(*m, split.validation, a.serving_fit, split.train);
  }
  const eval::ModelEvaluation eval = eval::EvaluateModel(*m, split.held_out, {8, 16, 24, 32, 44});
  metrics["held_out"] = eval::ToJson(eval);
  metrics["train_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  m->metrics = metrics;
  m->data = split.description;
  m->data["train_seed"] = a.train.seed;
  if (trains("vqvae") || trains("generator"))
    m->id = "gazecast-" + std::string(model::ToString(a.generator.fusion)) + "-seed" +
            std::to_string(a.train.seed);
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
      "Trains the hand-motion VQ-VAE, then the gaze-fused transformer on its codes, then the goal network, "
      "then fits the served blend on the validation subjects (or one stage, the rest taken from --init), on "
      "a "
      "data set folder or on synthetic subjects made in memory. The last --held-out subjects are kept out of "
      "training and measured at the end. Progress goes "
      "to stderr; same seed, same model.");
  app->add_option("--out", a->out, "the model file to write")->required();
  AddDataSourceOptions(app, &a->source);
  app->add_option("--held-out", a->held_out, "subjects kept out of training, the last in name order")
      ->check(CLI::Range(1, 98))
      ->capture_default_str();
  app->add_option("--stage", a->stage, "what to train")
      ->check(CLI::IsMember({"all", "vqvae", "generator", "goal", "serving"}))
      ->capture_default_str();
  app->add_option(
         "--init", a->init,
         "the model whose other networks a single stage keeps (serving: all of them; it fits only the "
         "served blend)")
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
  app->add_option(
         "--validation", a->validation,
         "the last training-side subjects kept from the networks to fit the served blend on (0: none, "
         "then the server serves the rules)")
      ->check(CLI::Range(0, 500))
      ->capture_default_str();
  app->add_option("--goal-steps", a->train.goal_steps, "goal network steps")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_flag("--no-augment", a->no_augment, "no augmentation at all");
  train::AugmentOptions& aug = a->train.augment;
  for (auto [flag, field, what] :
       {std::tuple{"--no-hand-size", &aug.hand_size, "hand size ±15 %"},
        {"--no-time-warp", &aug.time_warp, "reach speed ±25 % (time warping)"},
        {"--no-mirror", &aug.mirror, "left/right mirroring"},
        {"--no-gaze-noise", &aug.gaze_noise, "gaze offsets of 1–3° and jitter"},
        {"--no-gaze-latency", &aug.gaze_latency, "gaze delayed by up to 150 ms"},
        {"--no-gaze-dropout", &aug.gaze_dropout, "blinks and gaze losses"},
        {"--no-tracking-dropout", &aug.tracking_dropout, "hands lost for a few frames"},
        {"--no-keypoint-noise", &aug.keypoint_noise, "object key point and joint noise"}})
    app->add_flag_callback(
        flag, [field = field] { *field = false; }, std::string("no augmentation by ") + what);
  return {app, [a, app](const std::string&) {
            if (a->quick) {  // seconds, not minutes
              ApplyQuick(*app, {32, 16, 32, 32, 2, 1, 40, 4, 32, 5}, Setup(a.get()));
              if (app->count("--goal-steps") == 0) a->train.goal_steps = 40;
              if (app->count("--subjects") == 0) a->source.subjects = 4;
              if (app->count("--held-out") == 0) a->held_out = 1;
              if (app->count("--validation") == 0) a->validation = 1;
              a->serving_fit.weight_step =
                  0.25;  // a coarser blend grid: a sanitizer build fits it in seconds
              a->serving_fit.ramp_frames = {8};
              a->train.log_every = 10;
            }
            return Train(*a);
          }};
}

}  // namespace gazecast::tool
