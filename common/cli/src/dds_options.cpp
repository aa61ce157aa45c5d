#include "gazecast/cli/dds_options.hpp"

namespace gazecast::cli {

void AddDdsOptions(CLI::App& app, dds::DdsOptions* options, const std::string& role) {
  app.add_option("--domain", options->domain_id, "DDS domain id")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  app.add_option("--qos", options->qos_file,
                 "Fast DDS XML profiles; default: $FASTRTPS_DEFAULT_PROFILES_FILE, else the installed "
                 "gazecast_qos.xml")
      ->check(CLI::ExistingFile);
  AddSecurityOptions(app, options, role);
}

void AddSecurityOptions(CLI::App& app, dds::DdsOptions* options, const std::string& role) {
  options->role = role;
  app.add_option("--security", options->security_dir,
                 "DDS Security on: the folder scripts/make-dds-security.sh wrote (docs/security.md)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--role", options->role, "DDS Security identity and permissions to take from --security")
      ->check(CLI::IsMember(dds::SecurityRoles()))
      ->capture_default_str();
}

}  // namespace gazecast::cli
