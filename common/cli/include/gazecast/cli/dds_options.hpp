// The options every program on the bus takes: --domain, --qos, and --security with --role.
#pragma once

#include <CLI/CLI.hpp>

#include "gazecast/dds/participant.hpp"

namespace gazecast::cli {

// `role` is the program's own DDS Security role (the player: "sensor"); --role overrides it.
void AddDdsOptions(CLI::App& app, dds::DdsOptions* options, const std::string& role);
// Only --security and --role, for a program that takes its domain and QoS from elsewhere (the server).
void AddSecurityOptions(CLI::App& app, dds::DdsOptions* options, const std::string& role);

}  // namespace gazecast::cli
