#include <cstdio>
#include <cstring>
#include <exception>

#include "commands.hpp"

namespace {

struct Command {
  const char* name;
  int (*run)(int, char**);
  const char* summary;
};

constexpr Command kCommands[] = {
    {"synth", gazecast::cli::RunSynth, "generate the synthetic grasp data set"},
    {"stats", gazecast::cli::RunStats, "summarise a data set folder"},
    {"import-aria", gazecast::cli::RunImportAria, "convert Project Aria MPS outputs into a trial"},
    {"train", gazecast::cli::RunTrain, "train the forecasting model (VQ-VAE, then transformer)"},
    {"info", gazecast::cli::RunInfo, "print a model file's metadata, optionally re-evaluate it"},
    {"eval", gazecast::cli::RunEval, "the paper's evaluation: CS, CM, CSM folds, variants, baselines"},
};

void PrintUsage(std::FILE* out) {
  std::fprintf(out,
               "usage: gazecast COMMAND [ARGS]   (gazecast COMMAND --help for its options)\n\ncommands:\n");
  for (const auto& c : kCommands) std::fprintf(out, "  %-12s %s\n", c.name, c.summary);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    PrintUsage(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  for (const auto& c : kCommands) {
    if (std::strcmp(argv[1], c.name) != 0) continue;
    try {
      return c.run(argc - 1, argv + 1);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "gazecast %s: %s\n", c.name, e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "gazecast: unknown command '%s'\n\n", argv[1]);
  PrintUsage(stderr);
  return 2;
}
