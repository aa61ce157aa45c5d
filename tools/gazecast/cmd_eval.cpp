#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <thread>

#include "commands.hpp"
#include "eval_plot.hpp"
#include "gazecast/core/progress.hpp"
#include "gazecast/eval/claims.hpp"
#include "gazecast/eval/protocol.hpp"
#include "gazecast/eval/runner.hpp"
#include "gazecast/eval/tables.hpp"
#include "model_data.hpp"
#include "training_options.hpp"

namespace gazecast::tool {

namespace {

struct EvalArgs {
  std::string out;
  DataSource source;
  int folds = 5, run_folds = 0, jobs = 1, batch = 16;
  bool quick = false;
  std::string command;
  std::vector<std::string> settings = {"CS", "CM", "CSM"};
  eval::RunConfig run;
};

TrainingSetup Setup(EvalArgs* a) {
  return {&a->run.vq, &a->run.generator, &a->run.train, &a->batch};
}

bool AllFinite(const nlohmann::json& j) {
  if (j.is_number_float()) return std::isfinite(j.get<double>());
  if (j.is_structured())
    for (const auto& v : j)
      if (!AllFinite(v)) return false;
  return true;
}

void Write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

int Eval(EvalArgs a) {
  const std::filesystem::path out = a.out;
  eval::RunConfig& c = a.run;
  for (const auto& v : c.variants) model::ParseFusion(v);  // throws on an unknown name
  c.train.vq_batch = c.train.generator_batch = a.batch;
  const std::vector<std::string>& settings = a.settings;
  const int folds = a.folds, run_folds = a.run_folds;

  const auto start = std::chrono::steady_clock::now();
  if (a.source.extra_train_subjects > 0 &&
      std::find(settings.begin(), settings.end(), "LOSO") != settings.end())
    throw std::invalid_argument(
        "--train-subjects does not apply to LOSO (its test groups are drawn from every subject of each "
        "style)");
  const SubjectSplit data =
      LoadSplit(a.source.data_dir, a.source.subjects, a.source.synth_seed, 0, a.source.extra_train_subjects);
  // The folds are made of the data set's subjects; the extra ones are in no fold, so every split trains on
  // them (less the held-out motions, as for any training trial) and none tests on them.
  const std::set<std::string> extra(data.extra_train_subjects.begin(), data.extra_train_subjects.end());
  std::vector<Trial> folded;
  for (const Trial& t : data.train)
    if (!extra.count(t.subject)) folded.push_back(t);
  const auto groups = eval::SubjectFolds(folded, folds);
  std::vector<eval::EvalSplit> splits;
  for (const auto& s : settings)
    for (auto& split : eval::MakeSplits(s, data.train, groups, eval::kHeldOutMotions, run_folds))
      splits.push_back(std::move(split));

  const int jobs = std::clamp(a.jobs, 1, static_cast<int>(splits.size()));
  const double variants = static_cast<double>(c.variants.size());
  Progress progress(stderr, "eval",
                    {{"vqvae", static_cast<double>(splits.size()) * c.train.vq_steps},
                     {"generator", static_cast<double>(splits.size()) * variants * c.train.generator_steps},
                     {"goal", static_cast<double>(splits.size()) * c.train.goal_steps}},
                    jobs);
  c.train.progress = &progress;
  progress.Line(std::to_string(folded.size()) + " trials (and " +
                std::to_string(data.train.size() - folded.size()) + " of extra training subjects), " +
                std::to_string(groups.size()) + " folds, " + std::to_string(splits.size()) +
                " training sets × (1 VQ-VAE + " + std::to_string(c.variants.size()) + " generators)");
  std::vector<eval::SettingResult> results;  // one per split setting name, in the order they come
  for (const auto& split : splits)
    if (std::none_of(results.begin(), results.end(),
                     [&](const auto& r) { return r.setting == split.setting; })) {
      eval::SettingResult r;
      r.setting = split.setting;
      results.push_back(r);
    }
  std::vector<std::vector<eval::FoldResult>> split_results(splits.size());
  std::vector<std::exception_ptr> failures(splits.size());
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i = next++; i < splits.size(); i = next++) {
      progress.Line("training set " + std::to_string(i + 1) + "/" + std::to_string(splits.size()));
      try {
        split_results[i] = eval::RunSplit(splits[i], c);
      } catch (...) {
        failures[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> workers;
  for (int w = 1; w < jobs; ++w) workers.emplace_back(work);
  work();
  for (auto& w : workers) w.join();
  for (const auto& failure : failures)
    if (failure) std::rethrow_exception(failure);
  for (size_t i = 0; i < splits.size(); ++i)
    for (auto& r : results)
      if (r.setting == splits[i].setting)
        for (auto& f : split_results[i]) r.folds.push_back(std::move(f));
  for (auto& r : results) eval::Summarise(&r);

  nlohmann::json run = {{"command", a.command},
                        {"data", data.description},
                        {"folds", folds},
                        {"run_folds", run_folds},
                        {"fold_subjects", groups},
                        {"held_out_motions", eval::kHeldOutMotions},
                        {"input_frames", c.input_frames},
                        {"lead_frames", c.lead_frames},
                        {"validation_subject_count", c.validation_subjects},
                        {"variants", c.variants},
                        {"vq", model::ToJson(c.vq)},
                        {"generator", model::ToJson(c.generator)},
                        {"train",
                         {{"seed", c.train.seed},
                          {"vq_steps", c.train.vq_steps},
                          {"generator_steps", c.train.generator_steps},
                          {"batch", c.train.vq_batch},
                          {"vq_window", c.train.vq_window}}},
                        {"reach_peak_speed_m_per_s", c.reach_peak_speed},
                        {"jobs", jobs},
                        {"quick", a.quick},
                        {"seconds", progress.Elapsed()}};
  run["data"]["trials"] = folded.size();
  run["data"]["extra_train_trials"] = data.train.size() - folded.size();
  run["data"].erase("train_trials");
  run["data"].erase("held_out_trials");
  run["data"].erase("held_out_subjects");
  const nlohmann::json claims = eval::CheckClaims(results);
  nlohmann::json j = {{"run", run}, {"claims", claims}, {"settings", nlohmann::json::object()}};
  for (const auto& r : results) j["settings"][r.setting] = eval::ToJson(r);
  if (!AllFinite(j)) std::fprintf(stderr, "gazecast eval: warning: some numbers are not finite\n");

  std::vector<std::string> methods = c.variants;
  methods.insert(methods.end(), eval::kBaselines.begin(), eval::kBaselines.end());
  std::filesystem::create_directories(out);
  Write(out / "results.json", j.dump(2) + "\n");
  Write(out / "tables.md", eval::MarkdownReport(results, methods, run, claims));
  WriteFigure4(results, (out / "figure4.png").string());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("wrote %s/{results.json,tables.md,figure4.png} (%.0f s)\n", out.string().c_str(), seconds);
  return 0;
}

}  // namespace

Command AddEval(CLI::App& tool) {
  auto a = std::make_shared<EvalArgs>();
  eval::RunConfig& c = a->run;
  c.train.log_every = 1000;
  CLI::App* app = tool.add_subcommand(
      "eval",
      "The paper's evaluation (docs/evaluation.md): per setting and fold, trains a VQ-VAE and one generator "
      "per fusion variant on the fold's training trials only, and measures them, constant velocity, a "
      "minimum-jerk reach to the object nearest the gaze and the VQ-VAE reconstruction floor on the fold's "
      "test trials. Writes DIR/results.json, DIR/tables.md and DIR/figure4.png; progress (fold, variant, "
      "ETA) "
      "on stderr.");
  app->add_option("--out", a->out, "output folder")->required();
  AddDataSourceOptions(app, &a->source);
  app->add_option("--folds", a->folds, "cross-subject folds")
      ->check(CLI::Range(2, 99))
      ->capture_default_str();
  app->add_option(
         "--run-folds", a->run_folds,
         "train only the first N folds of CS and CSM (CM, one training set, is always tested on every "
         "group); 0: all")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app->add_option("--settings", a->settings, "evaluation settings")
      ->delimiter(',')
      ->check(CLI::IsMember({"CS", "CM", "CSM", "LOSO"}))
      ->capture_default_str();
  app->add_option("--variants", c.variants, "fusion variants")
      ->delimiter(',')
      ->check(CLI::IsMember({"linear", "conv", "sum", "none"}))
      ->capture_default_str();
  app->add_option("--frames", c.input_frames, "input lengths")
      ->delimiter(',')
      ->check(CLI::Range(4, 400))
      ->capture_default_str();
  app->add_option("--lead", c.lead_frames, "input windows start this many frames before the detected onset")
      ->check(CLI::Range(0, 200))
      ->capture_default_str();
  AddTrainingOptions(app, Setup(a.get()));
  app->add_flag("--quick", a->quick, "4 subjects, 2 folds, tiny models, a few steps (for tests)");
  app->add_option(
         "--validation", c.validation_subjects,
         "the last training subjects of each split (natural name order) kept from the networks to fit the "
         "served blend on")
      ->check(CLI::Range(1, 500))
      ->capture_default_str();
  app->add_option("--reach-speed", c.reach_peak_speed, "the minimum-jerk baseline's peak speed (m/s)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_option("--jobs", a->jobs,
                  "training sets trained at once, one thread each (results do not depend on it)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  return {app, [a, app](const std::string& command_line) {
            if (a->quick) {  // seconds in Release
              ApplyQuick(*app, {16, 8, 16, 16, 2, 1, 6, 2, 16, 2}, Setup(a.get()));
              if (app->count("--frames") == 0) a->run.input_frames = {8, 16, 24};
              a->run.train.goal_steps = 6;
              a->run.serving_fit.input_frames = {8, 16, 24};  // the sanitizer build fits 19 lengths slowly
              a->run.serving_fit.weight_step = 0.25;
              if (app->count("--subjects") == 0) a->source.subjects = 4;
              if (app->count("--folds") == 0) a->folds = 2;
            }
            a->command = command_line;
            return Eval(*a);
          }};
}

}  // namespace gazecast::tool
