#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "gazecast/core/trial_io.hpp"
#include "gazecast/data/synth/generator.hpp"

namespace gazecast::tool {
namespace {

struct SynthArgs {
  std::string out;
  synth::SynthOptions synth;
  bool quiet = false;
};

int Synth(const SynthArgs& a) {
  const std::string& out = a.out;
  std::filesystem::create_directories(out);
  for (const auto& stale : ListTrialFiles(out)) std::filesystem::remove(stale);

  const auto start = std::chrono::steady_clock::now();
  size_t written = 0;
  for (int s = 0; s < a.synth.subjects; ++s) {
    std::map<std::string, int> repetition;
    for (const Trial& trial : synth::GenerateSubject(s, a.synth)) {
      WriteTrial(trial, out + "/" + TrialFileName(trial, repetition[trial.motion]++));
      ++written;
    }
    if (!a.quiet) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "synth: subject %d/%d, %zu trials, %.1f s\n", s + 1, a.synth.subjects, written,
                   elapsed);
    }
  }
  const nlohmann::json manifest = {{"generator", "gazecast synth"},
                                   {"seed", a.synth.seed},
                                   {"subjects", a.synth.subjects},
                                   {"styles", a.synth.styles},
                                   {"grasps_per_object", a.synth.grasps_per_object},
                                   {"frame_rate", a.synth.frame_rate},
                                   {"trials", written},
                                   {"trial_format_version", kTrialFormatVersion}};
  std::ofstream(out + "/dataset.json") << manifest.dump(2) << '\n';
  std::printf("wrote %zu trials to %s\n", written, out.c_str());
  return 0;
}

}  // namespace

Command AddSynth(CLI::App& tool) {
  auto a = std::make_shared<SynthArgs>();
  CLI::App* app = tool.add_subcommand(
      "synth",
      "Writes the synthetic grasp data set (31 trials a subject, docs/synthetic-data.md) as "
      "DIR/<subject>_<motion>_<k>.trial.json plus DIR/dataset.json. Same seed, same files.");
  app->add_option("--out", a->out, "output folder")->required();
  app->add_option("--seed", a->synth.seed, "random seed")->capture_default_str();
  app->add_option("--subjects", a->synth.subjects, "number of subjects")
      ->check(CLI::Range(1, 99))
      ->capture_default_str();
  app->add_option(
         "--styles", a->synth.styles,
         "reach and gaze styles (docs/synthetic-data.md): reference, varied, or mixed (every other subject)")
      ->check(CLI::IsMember({"reference", "varied", "mixed"}))
      ->capture_default_str();
  app->add_flag("--quiet", a->quiet, "no progress lines");
  return {app, [a](const std::string&) { return Synth(*a); }};
}

}  // namespace gazecast::tool
