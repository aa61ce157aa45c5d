// Where the programs find the data they ship with (config/ and models/). One rule for the build tree, an
// installed tree and a moved one alike, and no path compiled in:
//   $GAZECAST_DATA_DIR when it is set, else <folder of the running executable>/../share/gazecast.
// An install puts the programs in <prefix>/bin and the data in <prefix>/share/gazecast; the build tree has
// the same layout (build/bin, and build/share/gazecast made at configure time with links to the sources).
// Two variables override single parts: $GAZECAST_CONFIG_DIR (the config folder) and $GAZECAST_MODEL (the
// default model file). A variable set to the empty string counts as unset.
#pragma once

#include <string>

namespace gazecast {

// The folder of the running executable (/proc/self/exe); throws std::runtime_error if it cannot be read.
std::string ExecutableDir();

std::string DataDir();           // $GAZECAST_DATA_DIR, else ExecutableDir()/../share/gazecast
std::string ConfigDir();         // $GAZECAST_CONFIG_DIR, else DataDir()/config
std::string DefaultModelPath();  // $GAZECAST_MODEL, else DataDir()/models/gazecast-default.safetensors

}  // namespace gazecast
