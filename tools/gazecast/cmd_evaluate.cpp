// gazecast evaluate: a model on every trial of a folder, the served forecast beside the learned one and the
// simple rules, for users to measure the shipped model on their own recordings.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "commands.hpp"
#include "eval_plot.hpp"
#include "gazecast/core/trial_io.hpp"
#include "gazecast/eval/model_evaluation.hpp"
#include "gazecast/model/model_file.hpp"
#include "gazecast/predict/predictor_factory.hpp"

namespace gazecast::tool {
namespace {

struct EvaluateArgs {
  std::string model = "default", data, out;
  std::vector<int> frames = {8, 12, 16, 20, 24, 28, 32, 36, 40, 44};
  int lead = 0;
};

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
  const std::vector<Trial> trials = LoadDataset(a.data);
  if (trials.empty()) throw std::invalid_argument(a.data + ": no trial files");
  const eval::ModelEvaluation e = eval::EvaluateModel(*m, trials, a.frames, a.lead);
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
  const std::string title = "gazecast evaluate: " + m->id + " on " + a.data;
  if (a.out.empty()) {
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  const std::filesystem::path out = a.out;
  std::filesystem::create_directories(out);
  std::ofstream(out / "results.json") << j.dump(2) << "\n";
  std::ofstream(out / "table.md") << Table(e, title);
  WriteCurves(e.methods, title, (out / "errors.png").string());
  WriteReliabilityDiagram(e.calibration, (out / "reliability.png").string());
  std::printf("%s", Table(e, title).c_str());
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
      "server "
      "counts them, and the served target's calibration. With --out: DIR/results.json, DIR/table.md, "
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
  app->add_option("--out", a->out, "output folder");
  return {app, [a](const std::string&) { return Evaluate(*a); }};
}

}  // namespace gazecast::tool
