#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "gazecast/cli_args.hpp"
#include "commands.hpp"
#include "gazecast/synth/generator.hpp"
#include "gazecast/trial_io.hpp"

namespace gazecast::cli {

int RunSynth(int argc, char** argv) {
  const Args args(argc, argv, {"out", "seed", "subjects"}, {"help", "quiet"});
  if (args.Has("help")) {
    std::printf(
        "usage: gazecast synth --out DIR [--seed N] [--subjects N] [--quiet]\n"
        "Writes the synthetic grasp data set (31 trials a subject, docs/synthetic-data.md) as\n"
        "DIR/<subject>_<motion>_<k>.trial.json plus DIR/dataset.json. Same seed, same files.\n");
    return 0;
  }
  synth::SynthOptions options;
  const std::string out = args.Require("out");
  options.seed = static_cast<uint64_t>(args.GetInt("seed", 1));
  options.subjects = static_cast<int>(args.GetInt("subjects", 15));
  if (options.subjects < 1 || options.subjects > 99)
    throw std::invalid_argument("--subjects must be in 1..99");
  std::filesystem::create_directories(out);
  for (const auto& stale : ListTrialFiles(out)) std::filesystem::remove(stale);

  const auto start = std::chrono::steady_clock::now();
  size_t written = 0;
  for (int s = 0; s < options.subjects; ++s) {
    std::map<std::string, int> repetition;
    for (const Trial& trial : synth::GenerateSubject(s, options)) {
      WriteTrial(trial, out + "/" + TrialFileName(trial, repetition[trial.motion]++));
      ++written;
    }
    if (!args.Has("quiet")) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "synth: subject %d/%d, %zu trials, %.1f s\n", s + 1, options.subjects, written,
                   elapsed);
    }
  }
  const nlohmann::json manifest = {{"generator", "gazecast synth"},
                                   {"seed", options.seed},
                                   {"subjects", options.subjects},
                                   {"grasps_per_object", options.grasps_per_object},
                                   {"frame_rate", options.frame_rate},
                                   {"trials", written},
                                   {"trial_format_version", kTrialFormatVersion}};
  std::ofstream(out + "/dataset.json") << manifest.dump(2) << '\n';
  std::printf("wrote %zu trials to %s\n", written, out.c_str());
  return 0;
}

}  // namespace gazecast::cli
