// The subcommands of the `gazecast` tool, one file each. Each declares its options on a CLI11 subcommand
// of the tool and returns what to run once the command line has been parsed.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace gazecast::tool {

struct Command {
  CLI::App* app;
  std::function<int(const std::string& command_line)> run;  // the whole command line, for records
};

Command AddSynth(CLI::App& tool);
Command AddStats(CLI::App& tool);
Command AddImportAria(CLI::App& tool);
Command AddTrain(CLI::App& tool);
Command AddInfo(CLI::App& tool);
Command AddEval(CLI::App& tool);
Command AddEvaluate(CLI::App& tool);

}  // namespace gazecast::tool
