// gazecast: data, training and evaluation of the gaze-guided hand-motion forecaster.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "commands.hpp"
#include "gazecast/cli/program.hpp"

int main(int argc, char** argv) {
  namespace tool = gazecast::tool;
  CLI::App app{"Data, training and evaluation of the gaze-guided hand-motion forecaster.", "gazecast"};
  app.require_subcommand(1);
  const std::vector<tool::Command> commands = {
      tool::AddSynth(app), tool::AddStats(app), tool::AddImportAria(app), tool::AddTrain(app),
      tool::AddInfo(app),  tool::AddEval(app),  tool::AddEvaluate(app)};
  const auto known = [&](const char* name) {
    return std::any_of(commands.begin(), commands.end(),
                       [name](const auto& c) { return c.app->get_name() == name; });
  };
  if (argc > 1 && argv[1][0] != '-' && !known(argv[1])) {
    std::fprintf(stderr, "gazecast: unknown command '%s'\n%s", argv[1], app.help().c_str());
    return 2;
  }
  std::string command_line = "gazecast";
  for (int i = 1; i < argc; ++i) command_line += std::string(" ") + argv[i];
  return gazecast::cli::RunProgram(app, argc, argv, [&] {
    for (const auto& c : commands)
      if (c.app->parsed()) return c.run(command_line);
    return 2;  // require_subcommand(1) makes this unreachable
  });
}
