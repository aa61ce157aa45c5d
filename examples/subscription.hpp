// One DDS participant with one reader of a gazecast topic. Its QoS come from the service's XML profiles by
// name (participant "gazecast_participant", a data_reader profile such as "forecast_reader"), so a reader
// here matches the server's writers the same way the service's own clients do.
#pragma once

#include <cstdio>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <functional>
#include <stdexcept>
#include <string>

namespace gazecast_example {

template <class PubSubType>
class Subscription : private eprosima::fastdds::dds::DataReaderListener {
 public:
  using Message = typename PubSubType::type;

  // `on_sample` runs on a Fast DDS thread for every valid sample.
  Subscription(int domain, const std::string& topic_name, const std::string& reader_profile,
               std::function<void(const Message&)> on_sample)
      : on_sample_(std::move(on_sample)) {
    using namespace eprosima::fastdds::dds;
    auto* factory = DomainParticipantFactory::get_instance();
    participant_ = factory->create_participant_with_profile(domain, "gazecast_participant");
    if (!participant_)
      throw std::runtime_error(
          "no participant: are the gazecast QoS profiles loaded (--qos or "
          "FASTRTPS_DEFAULT_PROFILES_FILE)?");
    TypeSupport type(new PubSubType());
    type.register_type(participant_);
    topic_ = participant_->create_topic(topic_name, type.get_type_name(), TOPIC_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
    if (!topic_ || !subscriber_) throw std::runtime_error("cannot create the topic " + topic_name);
    reader_ = subscriber_->create_datareader_with_profile(topic_, reader_profile, this);
    if (!reader_) throw std::runtime_error("no data_reader profile " + reader_profile);
  }
  ~Subscription() override {
    if (reader_) reader_->set_listener(nullptr);
    participant_->delete_contained_entities();
    eprosima::fastdds::dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  Subscription(const Subscription&) = delete;
  Subscription& operator=(const Subscription&) = delete;

 private:
  // Printed once a writer matches, so that a caller knows the subscription is ready before data flows.
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override {
    if (status.current_count_change > 0) {
      std::printf("matched %d writer(s)\n", status.current_count);
      std::fflush(stdout);
    }
  }
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    Message message;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&message, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      if (info.valid_data) on_sample_(message);
  }

  std::function<void(const Message&)> on_sample_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Topic* topic_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace gazecast_example
