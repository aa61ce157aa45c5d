#include "gazecast/cli/dds_options.hpp"

namespace gazecast::cli {

void AddDdsOptions(CLI::App& app, dds::DdsOptions* options) {
  app.add_option("--domain", options->domain_id, "DDS domain id")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  app.add_option("--qos", options->qos_file,
                 "Fast DDS XML profiles; default: $FASTRTPS_DEFAULT_PROFILES_FILE, else the installed "
                 "gazecast_qos.xml")
      ->check(CLI::ExistingFile);
}

}  // namespace gazecast::cli
