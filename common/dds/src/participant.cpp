#include "gazecast/dds/participant.hpp"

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

DdsParticipant::DdsParticipant(const DdsOptions& options) : qos_file_(LoadQosProfiles(options.qos_file)) {
  if (options.domain_id < 0 || options.domain_id > 232)
    throw std::invalid_argument("DDS domain id must be in 0..232, got " + std::to_string(options.domain_id));
  participant_ = DomainParticipantFactory::get_instance()->create_participant_with_profile(
      static_cast<uint32_t>(options.domain_id), options.participant_profile);
  if (!participant_)
    throw std::runtime_error("cannot create a participant from profile '" + options.participant_profile +
                             "' of " + qos_file_);
  publisher_ = participant_->create_publisher(eprosima::fastdds::dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(eprosima::fastdds::dds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw std::runtime_error("cannot create the DDS publisher or subscriber");
}

DdsParticipant::~DdsParticipant() {
  if (!participant_) return;
  participant_->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(participant_);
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
