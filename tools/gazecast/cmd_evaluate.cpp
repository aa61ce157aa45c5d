// gazecast evaluate: a model on every trial of a folder, the served forecast beside the learned one and the
// simple rules, for users to measure the shipped model on their own recordings.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "commands.hpp"
#include "eval_plot.hpp"
#include "gazecast/core/trial_io.hpp"
#include "gazecast/eval/model_evaluation.hpp"
#include "gazecast/eval/onset_agreement.hpp"
#include "gazecast/model/model_file.hpp"
#include "gazecast/predict/predictor_factory.hpp"

namespace gazecast::tool {
namespace {

struct EvaluateArgs {
  std::string model = "default", data, onset_reference, out;
  std::vector<int> frames = {8, 12, 16, 20, 24, 28, 32, 36, 40, 44};
  int lead = 0;
};

// The trials of `data` and their reference recordings, paired by file name: each file's namesake in
// `reference_dir` (files only there are ignored), or the trial itself when `reference_dir` is empty.
struct PairedTrials {
  std::vector<Trial> trials, references;
};
PairedTrials LoadTrials(const std::string& data, const std::string& reference_dir) {
  PairedTrials p;
  for (const auto& file : ListTrialFiles(data)) {
    p.trials.push_back(ReadTrial(file));
    if (reference_dir.empty()) continue;
    const auto reference = std::filesystem::path(reference_dir) / std::filesystem::path(file).filename();
    if (!std::filesystem::is_regular_file(reference))
      throw std::invalid_argument("--onset-reference: no " + reference.string() + " for " + file);
    p.references.push_back(ReadTrial(reference.string()));
    const std::string mismatch = eval::ReferenceMismatch(p.trials.back(), p.references.back());
    if (!mismatch.empty())
      throw std::invalid_argument("--onset-reference: " + reference.string() + " is not a recording of " +
                                  file + ": " + mismatch);
  }
  if (p.trials.empty()) throw std::invalid_argument(data + ": no trial files");
  if (reference_dir.empty()) p.references = p.trials;
  return p;
}

// The model's tracker, and the same with fixed thresholds when it follows the tracker's noise.
struct TrackerComparison {
  std::string reference;  // folder
  eval::OnsetTolerance tolerance;
  eval::OnsetAgreement model, fixed_thresholds;
  bool follows_noise = false;
};

TrackerComparison CompareTrackers(const PairedTrials& p, const OnsetConfig& config,
                                  const std::string& reference) {
  TrackerComparison c;
  c.reference = reference;
  c.model = eval::MeasureOnsets(p.trials, p.references, config, c.tolerance);
  c.follows_noise = config.noise_speed > 0;
  OnsetConfig fixed = config;
  fixed.noise_speed = 0;
  if (c.follows_noise) c.fixed_thresholds = eval::MeasureOnsets(p.trials, p.references, fixed, c.tolerance);
  return c;
}

nlohmann::json ToJson(const TrackerComparison& c) {
  nlohmann::json j = {{"reference", c.reference},
                      {"early_frames", c.tolerance.early},
                      {"late_frames", c.tolerance.late},
                      {"tolerance_frame_rate_hz", c.tolerance.frame_rate},
                      {"model", eval::ToJson(c.model)}};
  if (c.follows_noise) j["fixed_thresholds"] = eval::ToJson(c.fixed_thresholds);
  return j;
}

std::string OnsetTable(const TrackerComparison& c) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "\n## Onsets\n\nThe onset the tracker finds against the offline onset of %s: early more than "
                "%d frames before it, late more than %d after it (frames at %g Hz).\n\n",
                c.reference.c_str(), c.tolerance.early, c.tolerance.late, c.tolerance.frame_rate);
  std::string md = buf;
  md += "| tracker | trials | early | on time | late | no reach | mean offset (frames) |\n";
  md += "| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  auto row = [&](const char* name, const eval::OnsetAgreement& a) {
    const double trials_per_percent = std::max(1, a.trials) / 100.0;
    std::snprintf(buf, sizeof buf, "| %s | %d | %.1f %% | %.1f %% | %.1f %% | %.1f %% | %+.2f |\n", name,
                  a.trials, a.early / trials_per_percent, a.on_time / trials_per_percent,
                  a.late / trials_per_percent, a.not_found / trials_per_percent, a.mean_offset_frames);
    md += buf;
  };
  row(c.follows_noise ? "the model's (following the noise)" : "the model's (fixed thresholds)", c.model);
  if (c.follows_noise) row("fixed thresholds", c.fixed_thresholds);
  return md;
}

std::string Table(const eval::ModelEvaluation& e, const std::string& title) {
  std::string md = "# " + title + "\n\n" + std::to_string(e.trials) + " trials (" +
                   std::to_string(e.trials_without_reach) +
                   " without a reach the onset tracker finds, left out); input frames counted from " +
                   std::to_string(e.lead_frames) + " frames before the detected onset. Errors in m.\n";
  char buf[128];
  for (const char* metric : {"end-pose", "average"}) {
    md += std::string("\n## ") + (metric[0] == 'e' ? "End-pose position error" : "Average position error") +
          "\n\n| method |";
    const auto& served = e.methods.at("served");
    for (const auto& [n, v] : served) md += " " + std::to_string(n) + " |";
    md += "\n| --- |";
    for (size_t i = 0; i < served.size(); ++i) md += " ---: |";
    md += "\n| trials |";
    for (const auto& [n, v] : served) md += " " + std::to_string(v.trials) + " |";
    md += "\n";
    for (const auto& method : eval::kServingMethods) {
      md += "| " + eval::MethodLabel(method) + " |";
      for (const auto& [n, v] : e.methods.at(method)) {
        std::snprintf(buf, sizeof buf, " %.4f |", metric[0] == 'e' ? v.end_pose : v.average);
        md += v.trials > 0 ? std::string(buf) : std::string(" – |");
      }
      md += "\n";
    }
  }
  md +=
      "\n## The served target\n\n| input frames | forecasts | right | mean probability | ECE |\n| ---: | "
      "---: | ---: | ---: | ---: |\n";
  for (const auto& [n, c] : e.calibration.by_length) {
    std::snprintf(buf, sizeof buf, "| %d | %d | %.2f | %.2f | %.3f |\n", n, c.forecasts, c.accuracy,
                  c.mean_probability, c.expected_calibration_error);
    md += buf;
  }
  const auto& all = e.calibration.all;
  std::snprintf(buf, sizeof buf, "| all | %d | %.2f | %.2f | %.3f |\n", all.forecasts, all.accuracy,
                all.mean_probability, all.expected_calibration_error);
  md += buf;
  std::snprintf(buf, sizeof buf, "\nVQ-VAE reconstruction palm error of the trials from onset: %.4f m\n",
                e.reconstruction_palm_error);
  return md + buf;
}

int Evaluate(const EvaluateArgs& a) {
  const std::string file = a.model == "default" ? DefaultModelFile() : a.model;
  const auto m = model::LoadModelForInference(file);
  const PairedTrials paired = LoadTrials(a.data, a.onset_reference);
  const eval::ModelEvaluation e = eval::EvaluateModel(*m, paired.trials, a.frames, a.lead);
  const TrackerComparison onsets =
      CompareTrackers(paired, m->onset, a.onset_reference.empty() ? a.data : a.onset_reference);
  std::string left_out;
  for (int n : a.frames)
    if (!e.methods.at("served").count(n)) left_out += " " + std::to_string(n);
  if (!left_out.empty())
    std::fprintf(stderr,
                 "gazecast evaluate: left out, fewer frames than the model needs at the data's rate:%s\n",
                 left_out.c_str());
  nlohmann::json j = eval::ToJson(e);
  j["model"] = {{"file", file}, {"id", m->id}, {"variant", model::ToString(m->generator_config.fusion)}};
  j["data"] = a.data;
  j["onsets"] = ToJson(onsets);
  const std::string title = "gazecast evaluate: " + m->id + " on " + a.data;
  if (a.out.empty()) {
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  const std::filesystem::path out = a.out;
  std::filesystem::create_directories(out);
  std::ofstream(out / "results.json") << j.dump(2) << "\n";
  const std::string table = Table(e, title) + OnsetTable(onsets);
  std::ofstream(out / "table.md") << table;
  WriteCurves(e.methods, title, (out / "errors.png").string());
  WriteReliabilityDiagram(e.calibration, (out / "reliability.png").string());
  std::printf("%s", table.c_str());
  std::printf("wrote %s/{results.json,table.md,errors.png,reliability.png}\n", out.string().c_str());
  return 0;
}

}  // namespace

Command AddEvaluate(CLI::App& tool) {
  auto a = std::make_shared<EvaluateArgs>();
  CLI::App* app = tool.add_subcommand(
      "evaluate",
      "Measures a model on every trial of a folder (no subject filter): the served forecast, the learned one "
      "alone, constant velocity and the minimum-jerk reach to the gazed object, on windows counted as the "
      "server counts them; the served target's calibration; and where the reach tracker finds each onset "
      "against the offline estimate (early, on time, late), with the model's tracker and with fixed "
      "thresholds. With --out: DIR/results.json, DIR/table.md, "
      "DIR/errors.png (Figure 4 style) and DIR/reliability.png; else the JSON on stdout.");
  app->add_option("MODEL", a->model, "a model file, or default (the shipped model)")->capture_default_str();
  app->add_option("--data", a->data, "a data set folder of *.trial.json")
      ->required()
      ->check(CLI::ExistingDirectory);
  app->add_option("--frames", a->frames, "input lengths")
      ->delimiter(',')
      ->check(CLI::Range(4, 400))
      ->capture_default_str();
  app->add_option("--lead", a->lead, "count input frames from this many frames before the detected onset")
      ->check(CLI::Range(0, 200))
      ->capture_default_str();
  app->add_option(
         "--onset-reference", a->onset_reference,
         "a folder of the same trial files as recorded before a sensor was degraded: onsets are "
         "measured against their offline onsets; files only there are ignored (default: --data's own)")
      ->check(CLI::ExistingDirectory);
  app->add_option("--out", a->out, "output folder");
  return {app, [a](const std::string&) { return Evaluate(*a); }};
}

}  // namespace gazecast::tool
