#include "gazecast/dds/participant.hpp"

#include <algorithm>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <filesystem>
#include <mutex>
#include <stdexcept>

#include "gazecast/core/data_paths.hpp"

namespace gazecast::dds {

using eprosima::fastdds::dds::DomainParticipantFactory;
using eprosima::fastrtps::types::ReturnCode_t;

std::string DefaultQosFile() {
  return ConfigDir() + "/gazecast_qos.xml";
}

std::string LoadQosProfiles(const std::string& qos_file) {
  static std::mutex mutex;
  static std::map<std::string, bool> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  std::string file = qos_file;
  if (file.empty()) {
    const char* env = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE");
    if (env && *env) return env;  // Fast DDS loads it itself when the factory starts
    file = DefaultQosFile();
  }
  if (loaded.count(file)) return file;
  if (!std::filesystem::is_regular_file(file))
    throw std::runtime_error("QoS profiles file not found: " + file);
  if (DomainParticipantFactory::get_instance()->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("QoS profiles file is not valid Fast DDS XML: " + file);
  loaded[file] = true;
  return file;
}

const std::vector<std::string>& SecurityRoles() {
  static const std::vector<std::string> roles = {"server", "sensor", "robot", "logger", "viz", "ros2"};
  return roles;
}

namespace {

// The builtin plugins' properties for one role's files of a make-dds-security.sh folder.
void AddSecurity(const DdsOptions& options, eprosima::fastdds::dds::DomainParticipantQos* qos) {
  namespace fs = std::filesystem;
  const auto& roles = SecurityRoles();
  if (std::find(roles.begin(), roles.end(), options.role) == roles.end())
    throw std::invalid_argument("no DDS Security role '" + options.role +
                                "': expected server, sensor, robot, logger, viz or ros2");
  const fs::path dir = fs::absolute(options.security_dir);
  const fs::path role = dir / options.role;
  for (const fs::path& file : {dir / "ca.cert.pem", dir / "governance.p7s", role / "cert.pem",
                               role / "key.pem", role / "permissions.p7s"})
    if (!fs::is_regular_file(file))
      throw std::runtime_error("DDS Security: no " + file.string() +
                               " (make the folder with scripts/make-dds-security.sh)");
  auto uri = [](const fs::path& file) { return "file://" + file.string(); };
  auto& properties = qos->properties().properties();
  const std::pair<const char*, std::string> settings[] = {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", uri(dir / "ca.cert.pem")},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(role / "cert.pem")},
      {"dds.sec.auth.builtin.PKI-DH.private_key", uri(role / "key.pem")},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(dir / "ca.cert.pem")},
      {"dds.sec.access.builtin.Access-Permissions.governance", uri(dir / "governance.p7s")},
      {"dds.sec.access.builtin.Access-Permissions.permissions", uri(role / "permissions.p7s")},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
  for (const auto& [name, value] : settings) properties.emplace_back(name, value);
}

}  // namespace

DdsParticipant::DdsParticipant(const DdsOptions& options)
    : qos_file_(LoadQosProfiles(options.qos_file)),
      security_role_(options.security_dir.empty() ? "" : options.role) {
  if (options.domain_id < 0 || options.domain_id > 232)
    throw std::invalid_argument("DDS domain id must be in 0..232, got " + std::to_string(options.domain_id));
  auto* factory = DomainParticipantFactory::get_instance();
  // $FASTRTPS_DEFAULT_PROFILES_FILE, which only participant creation loads by itself
  factory->load_profiles();
  eprosima::fastdds::dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(options.participant_profile, qos) != ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("no participant profile '" + options.participant_profile + "' in " + qos_file_);
  if (!options.security_dir.empty()) AddSecurity(options, &qos);
  participant_ = factory->create_participant(static_cast<uint32_t>(options.domain_id), qos);
  if (!participant_)
    throw std::runtime_error(
        "cannot create a participant from profile '" + options.participant_profile + "' of " + qos_file_ +
        (options.security_dir.empty() ? std::string()
                                      : " with the DDS Security files of " + options.security_dir +
                                            " (role " + options.role + "): are they valid and signed?"));
  publisher_ = participant_->create_publisher(eprosima::fastdds::dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(eprosima::fastdds::dds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw std::runtime_error("cannot create the DDS publisher or subscriber");
}

DdsParticipant::~DdsParticipant() {
  if (!participant_) return;
  participant_->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

std::string DdsParticipant::Refusal(const std::string& action, const std::string& topic_name) const {
  if (security_role_.empty())
    return "cannot " + action + " " + topic_name + " (Fast DDS refused the endpoint)";
  return "cannot " + action + " " + topic_name + ": the DDS Security permissions of role '" + security_role_ +
         "' do not allow it (--role)";
}

eprosima::fastdds::dds::Topic* DdsParticipant::GetTopic(const std::string& name,
                                                        eprosima::fastdds::dds::TypeSupport type) {
  auto it = topics_.find(name);
  if (it != topics_.end()) return it->second;
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK &&
      !participant_->find_type(type.get_type_name()))
    throw std::runtime_error("cannot register DDS type " + type.get_type_name());
  auto* topic =
      participant_->create_topic(name, type.get_type_name(), eprosima::fastdds::dds::TOPIC_QOS_DEFAULT);
  if (!topic) throw std::runtime_error("cannot create DDS topic " + name);
  topics_[name] = topic;
  return topic;
}

}  // namespace gazecast::dds
