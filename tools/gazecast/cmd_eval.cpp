#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "eval_plot.hpp"
#include "gazecast/cli_args.hpp"
#include "gazecast/eval/claims.hpp"
#include "gazecast/eval/protocol.hpp"
#include "gazecast/eval/runner.hpp"
#include "gazecast/eval/tables.hpp"
#include "model_data.hpp"

namespace gazecast::cli {

namespace {

constexpr const char* kUsage =
    "usage: gazecast eval --out DIR [--data DIR | --subjects N --synth-seed N] [--folds N] [--run-folds N]\n"
    "                     [--settings CS,CM,CSM] [--variants linear,conv,sum,none] [--frames 8,12,...,44]\n"
    "                     [--lead N] [--seed N] [--quick] [--vq-steps N] [--generator-steps N] [--batch N]\n"
    "                     [--width N] [--code-dim N] [--codes N] [--dim N] [--layers N] [--heads N]\n"
    "                     [--reach-speed M_PER_S] [--jobs N]\n"
    "The paper's evaluation (docs/evaluation.md): per setting and fold, trains a VQ-VAE and one generator "
    "per\n"
    "fusion variant on the fold's training trials only, and measures them, constant velocity, a "
    "minimum-jerk\n"
    "reach to the object nearest the gaze and the VQ-VAE reconstruction floor on the fold's test trials.\n"
    "Writes DIR/results.json, DIR/tables.md and DIR/figure4.png; progress (fold, variant, ETA) on stderr.\n"
    "Defaults: 15 synthetic subjects of seed 1, 5 folds, the model's default sizes and `gazecast train`'s\n"
    "steps (3000 VQ-VAE, 3000 generator). --run-folds N trains only the first N folds of CS and CSM (CM,\n"
    "one training set, is always tested on every group). --jobs N trains N training sets at once (one "
    "thread\n"
    "each; the results do not depend on N). --quick: 4 subjects, 2 folds, tiny models, a few "
    "steps (for tests).\n";

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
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

}  // namespace

int RunEval(int argc, char** argv) {
  const Args args(
      argc, argv,
      {"out",    "data", "subjects", "synth-seed", "folds",           "run-folds", "settings", "variants",
       "frames", "lead", "seed",     "vq-steps",   "generator-steps", "batch",     "width",    "code-dim",
       "codes",  "dim",  "layers",   "heads",      "reach-speed",     "jobs"},
      {"help", "quick"});
  if (args.Has("help")) {
    std::printf("%s", kUsage);
    return 0;
  }
  const bool quick = args.Has("quick");
  const std::filesystem::path out = args.Require("out");

  eval::RunConfig c;
  c.train.seed = static_cast<uint64_t>(args.GetInt("seed", 1));
  c.train.log_every = 1000;
  if (quick) {  // seconds in Release: tiny networks, a handful of steps
    c.vq.width = 16, c.vq.code_dim = 8, c.vq.codes = 16, c.vq.res_depth = 1;
    c.generator.dim = 16, c.generator.heads = 2, c.generator.layers = 1;
    c.train.vq_steps = c.train.generator_steps = 6;
    c.train.vq_batch = c.train.generator_batch = 2;
    c.train.vq_window = 16;
    c.train.warmup_steps = 2;
    c.train.start_offset_step = 12;
    c.train.progress = nullptr;
    c.input_frames = {8, 24, 44};
  }
  c.vq.width = static_cast<int>(args.GetInt("width", c.vq.width));
  c.vq.code_dim = static_cast<int>(args.GetInt("code-dim", c.vq.code_dim));
  c.vq.codes = static_cast<int>(args.GetInt("codes", c.vq.codes));
  c.generator.dim = static_cast<int>(args.GetInt("dim", c.generator.dim));
  c.generator.layers = static_cast<int>(args.GetInt("layers", c.generator.layers));
  c.generator.heads = static_cast<int>(args.GetInt("heads", c.generator.heads));
  c.train.vq_steps = static_cast<int>(args.GetInt("vq-steps", c.train.vq_steps));
  c.train.generator_steps = static_cast<int>(args.GetInt("generator-steps", c.train.generator_steps));
  c.train.vq_batch = c.train.generator_batch = static_cast<int>(args.GetInt("batch", c.train.vq_batch));
  c.lead_frames = static_cast<int>(args.GetInt("lead", c.lead_frames));
  c.reach_peak_speed = args.GetDouble("reach-speed", c.reach_peak_speed);
  if (args.Has("variants")) c.variants = SplitList(args.Get("variants", ""));
  for (const auto& v : c.variants) model::ParseFusion(v);  // throws on an unknown name
  if (args.Has("frames")) {
    c.input_frames.clear();
    for (const auto& s : SplitList(args.Get("frames", ""))) c.input_frames.push_back(std::stoi(s));
  }
  const std::vector<std::string> settings = SplitList(args.Get("settings", "CS,CM,CSM"));
  const int folds = static_cast<int>(args.GetInt("folds", quick ? 2 : 5));
  const int run_folds = static_cast<int>(args.GetInt("run-folds", 0));

  const auto start = std::chrono::steady_clock::now();
  const SubjectSplit data =
      LoadSplit(args.Get("data", ""), static_cast<int>(args.GetInt("subjects", quick ? 4 : 15)),
                args.GetInt("synth-seed", 1), 0);
  const auto groups = eval::SubjectFolds(data.train, folds);
  std::vector<eval::EvalSplit> splits;
  for (const auto& s : settings)
    for (auto& split : eval::MakeSplits(s, data.train, groups, eval::kHeldOutMotions, run_folds))
      splits.push_back(std::move(split));

  const int jobs = std::clamp(static_cast<int>(args.GetInt("jobs", 1)), 1, static_cast<int>(splits.size()));
  const double variants = static_cast<double>(c.variants.size());
  eval::Progress progress(stderr, static_cast<double>(splits.size()) * c.train.vq_steps,
                          static_cast<double>(splits.size()) * variants * c.train.generator_steps, jobs);
  progress.Line(std::to_string(data.train.size()) + " trials, " + std::to_string(groups.size()) + " folds, " +
                std::to_string(splits.size()) + " training sets × (1 VQ-VAE + " +
                std::to_string(c.variants.size()) + " generators)");
  std::vector<eval::SettingResult> results;
  for (const auto& s : settings) {
    eval::SettingResult r;
    r.setting = s;
    results.push_back(r);
  }
  std::vector<std::vector<eval::FoldResult>> split_results(splits.size());
  std::vector<std::exception_ptr> failures(splits.size());
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i = next++; i < splits.size(); i = next++) {
      progress.Line("training set " + std::to_string(i + 1) + "/" + std::to_string(splits.size()));
      try {
        split_results[i] = eval::RunSplit(splits[i], c, &progress);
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

  std::string command = "gazecast";
  for (int i = 0; i < argc; ++i) command += std::string(" ") + argv[i];
  nlohmann::json run = {{"command", command},
                        {"data", data.description},
                        {"folds", folds},
                        {"run_folds", run_folds},
                        {"fold_subjects", groups},
                        {"held_out_motions", eval::kHeldOutMotions},
                        {"input_frames", c.input_frames},
                        {"lead_frames", c.lead_frames},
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
                        {"quick", quick},
                        {"seconds", progress.Elapsed()}};
  run["data"]["trials"] = data.train.size();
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

}  // namespace gazecast::cli
