// What every program shares: options declared once with CLI11 (typed, checked, the help generated from
// them) and one way to end. RunProgram parses the command line and runs the program's body:
//   --help        the generated help on stdout, exit 0
//   a bad option  "name: what was wrong with which option" and a pointer to --help on stderr, exit 2
//   an exception  escaping the body: "name: what" on stderr, exit 1
// where name is the program and the subcommand chosen, e.g. "gazecast train".
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace gazecast::cli {

int RunProgram(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

// A CLI11 error reported the way RunProgram does; returns the exit code.
int ReportParseError(const CLI::App& app, const CLI::ParseError& e);

}  // namespace gazecast::cli
