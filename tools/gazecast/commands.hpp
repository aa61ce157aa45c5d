// The subcommands of the `gazecast` tool, one file each; argv[0] is the subcommand's name.
#pragma once

namespace gazecast::cli {

int RunSynth(int argc, char** argv);
int RunStats(int argc, char** argv);
int RunImportAria(int argc, char** argv);
int RunTrain(int argc, char** argv);
int RunInfo(int argc, char** argv);
int RunEval(int argc, char** argv);

}  // namespace gazecast::cli
