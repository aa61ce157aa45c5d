// One DDS domain participant with its publisher and subscriber, created from the XML QoS profiles.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <string>
#include <vector>

namespace gazecast::dds {

struct DdsOptions {
  int domain_id = 0;
  std::string qos_file;  // empty: FASTRTPS_DEFAULT_PROFILES_FILE if set, else DefaultQosFile()
  std::string participant_profile = "gazecast_participant";
  // DDS Security (docs/security.md): the folder scripts/make-dds-security.sh wrote, and whose identity and
  // permissions in it this participant takes. Empty folder: no security.
  std::string security_dir;
  std::string role;
};

// The DDS Security roles of scripts/make-dds-security.sh: server, sensor, robot, logger, viz, ros2.
const std::vector<std::string>& SecurityRoles();

// gazecast_qos.xml in the config folder (gazecast/core/data_paths.hpp: installed, moved or build tree).
std::string DefaultQosFile();

// Loads the QoS profiles once per process; throws std::runtime_error naming the file on failure.
// Returns the file that was loaded (or the environment's, which Fast DDS loads itself).
std::string LoadQosProfiles(const std::string& qos_file);

class DdsParticipant {
 public:
  explicit DdsParticipant(const DdsOptions& options);
  ~DdsParticipant();
  DdsParticipant(const DdsParticipant&) = delete;
  DdsParticipant& operator=(const DdsParticipant&) = delete;

  // The topic of that name, created on first use with its type registered.
  eprosima::fastdds::dds::Topic* GetTopic(const std::string& name, eprosima::fastdds::dds::TypeSupport type);

  eprosima::fastdds::dds::DomainParticipant* Participant() const { return participant_; }
  eprosima::fastdds::dds::Publisher* Publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* Subscriber() const { return subscriber_; }
  const std::string& QosFile() const { return qos_file_; }
  // Why an endpoint of a known profile was not created: "cannot read rt/gazecast/hands: ...".
  std::string Refusal(const std::string& action, const std::string& topic_name) const;

 private:
  std::string qos_file_;
  std::string security_role_;  // empty without DDS Security
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

}  // namespace gazecast::dds
