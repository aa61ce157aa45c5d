// The options both examples share, read from argv by hand (the examples depend on nothing but the package).
#pragma once

#include <string>
#include <vector>

namespace gazecast_example {

struct Args {
  int domain = 0;
  std::string qos_file;  // empty: $FASTRTPS_DEFAULT_PROFILES_FILE, which Fast DDS loads itself
  double timeout = 30.0;
  int count = 1;
  double max_age = 5.0;
  std::vector<std::string> devices;
};

// Throws std::invalid_argument naming the option; `usage` is printed by the caller.
Args ParseArgs(int argc, char** argv);

// Loads the profiles file if one was given; throws std::runtime_error if Fast DDS refuses it.
void LoadProfiles(const Args& args);

}  // namespace gazecast_example
