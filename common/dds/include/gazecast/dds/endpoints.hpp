// Typed writers and readers over a DdsParticipant, their QoS taken from named XML profiles.
#pragma once

#include <atomic>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <functional>
#include <stdexcept>
#include <string>

#include "gazecast/dds/participant.hpp"

namespace gazecast::dds {

template <class PubSubType>
class TopicWriter {
 public:
  using Message = typename PubSubType::type;

  TopicWriter(DdsParticipant& p, const std::string& topic_name, const std::string& profile)
      : participant_(p) {
    auto* topic = p.GetTopic(topic_name, eprosima::fastdds::dds::TypeSupport(new PubSubType()));
    writer_ = p.Publisher()->create_datawriter_with_profile(topic, profile);
    eprosima::fastdds::dds::DataWriterQos qos;
    if (!writer_ && p.Publisher()->get_datawriter_qos_from_profile(profile, qos) !=
                        eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      throw std::runtime_error("no data_writer profile '" + profile + "' in " + p.QosFile());
    if (!writer_) throw std::runtime_error(p.Refusal("write", topic_name));
  }
  ~TopicWriter() { participant_.Publisher()->delete_datawriter(writer_); }
  TopicWriter(const TopicWriter&) = delete;
  TopicWriter& operator=(const TopicWriter&) = delete;

  bool Write(const Message& message) { return writer_->write(const_cast<Message*>(&message)); }
  // As Write, with `wall_seconds` (WallClockSeconds(), the clock Fast DDS stamps with) as the sample's
  // source timestamp instead of the moment Fast DDS takes it. Callers on several threads keep the stamps in
  // the order of their writes (readers may order samples by source timestamp).
  bool WriteStamped(const Message& message, double wall_seconds) {
    return writer_->write_w_timestamp(const_cast<Message*>(&message), eprosima::fastdds::dds::HANDLE_NIL,
                                      eprosima::fastrtps::Time_t(wall_seconds)) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }
  int MatchedReaders() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }
  // Blocks until every matched reliable reader acknowledged what was written, or the timeout passes.
  bool WaitForAcknowledgments(double seconds) {
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(seconds)) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }

 private:
  DdsParticipant& participant_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

// Calls `on_sample` (on a Fast DDS thread) for every valid sample taken.
template <class PubSubType>
class TopicReader : private eprosima::fastdds::dds::DataReaderListener {
 public:
  using Message = typename PubSubType::type;
  using Callback = std::function<void(const Message&, const eprosima::fastdds::dds::SampleInfo&)>;

  TopicReader(DdsParticipant& p, const std::string& topic_name, const std::string& profile,
              Callback on_sample)
      : participant_(p), on_sample_(std::move(on_sample)) {
    auto* topic = p.GetTopic(topic_name, eprosima::fastdds::dds::TypeSupport(new PubSubType()));
    reader_ = p.Subscriber()->create_datareader_with_profile(topic, profile, this);
    eprosima::fastdds::dds::DataReaderQos qos;
    if (!reader_ && p.Subscriber()->get_datareader_qos_from_profile(profile, qos) !=
                        eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      throw std::runtime_error("no data_reader profile '" + profile + "' in " + p.QosFile());
    if (!reader_) throw std::runtime_error(p.Refusal("read", topic_name));
  }
  ~TopicReader() {
    reader_->set_listener(nullptr);
    participant_.Subscriber()->delete_datareader(reader_);
  }
  TopicReader(const TopicReader&) = delete;
  TopicReader& operator=(const TopicReader&) = delete;

  int MatchedWriters() const { return matched_.load(); }
  uint64_t SamplesLost() const { return lost_.load(); }

 private:
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    Message message;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&message, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      if (info.valid_data) on_sample_(message, info);
  }
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override {
    matched_ = status.current_count;
  }
  void on_sample_lost(eprosima::fastdds::dds::DataReader*,
                      const eprosima::fastdds::dds::SampleLostStatus& status) override {
    lost_ = static_cast<uint64_t>(status.total_count);
  }

  DdsParticipant& participant_;
  Callback on_sample_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::atomic<int> matched_{0};
  std::atomic<uint64_t> lost_{0};
};

}  // namespace gazecast::dds
