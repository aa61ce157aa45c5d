#include "gazecast/cli/program.hpp"

#include <cstdio>

namespace gazecast::cli {
namespace {

// "gazecast train": the program and the subcommands chosen on its command line.
std::string CommandName(const CLI::App& app) {
  std::string name = app.get_name();
  for (const CLI::App* sub = &app; !sub->get_subcommands().empty();) {
    sub = sub->get_subcommands().front();
    name += " " + sub->get_name();
  }
  return name;
}

// Numbers that do not parse are reported with what was expected ("--seed: expected an integer, got 'lots'")
// rather than CLI11's bare "Could not convert".
void ExplainNumbers(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    const std::string type = option->get_type_name();
    const bool integer = type == "INT" || type == "UINT", number = integer || type == "FLOAT";
    if (!number) continue;
    option->check(CLI::Validator(
        [integer](std::string& text) -> std::string {
          long long as_integer = 0;
          double as_number = 0;
          const bool ok = integer ? CLI::detail::lexical_cast(text, as_integer)
                                  : CLI::detail::lexical_cast(text, as_number);
          return ok ? ""
                    : std::string("expected ") + (integer ? "an integer" : "a number") + ", got '" + text +
                          "'";
        },
        ""));
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) ExplainNumbers(*sub);
}

}  // namespace

int ReportParseError(const CLI::App& app, const CLI::ParseError& e) {
  if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {  // --help
    std::fputs(app.help().c_str(), stdout);
    return 0;
  }
  const std::string name = CommandName(app);
  std::fprintf(stderr, "%s: %s\nRun '%s --help' for the options.\n", name.c_str(), e.what(), name.c_str());
  return 2;
}

int RunProgram(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  ExplainNumbers(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return ReportParseError(app, e);
  }
  try {
    return body();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", CommandName(app).c_str(), e.what());
    return 1;
  }
}

}  // namespace gazecast::cli
