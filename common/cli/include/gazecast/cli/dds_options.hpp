// The options every program on the bus takes: --domain and --qos.
#pragma once

#include <CLI/CLI.hpp>

#include "gazecast/dds/participant.hpp"

namespace gazecast::cli {

void AddDdsOptions(CLI::App& app, dds::DdsOptions* options);

}  // namespace gazecast::cli
