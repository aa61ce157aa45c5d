#include "recorder.hpp"

#include <sstream>
#include <stdexcept>

#include "gazecast/dds/convert.hpp"

namespace gazecast::logger {

Recorder::Recorder(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error(path + ": cannot open for writing");
}

Recorder::~Recorder() {
  if (file_) std::fclose(file_);
}

void Recorder::Record(const char* topic, const nlohmann::json& sample,
                      const eprosima::fastdds::dds::SampleInfo& info) {
  std::ostringstream writer;
  writer << info.sample_identity.writer_guid();
  const int64_t sequence = info.sample_identity.sequence_number().to64long();
  const nlohmann::json line = {{"topic", topic},
                               {"received", dds::WallClockSeconds()},
                               {"writer", writer.str()},
                               {"seq", sequence},
                               {"sample", sample}};
  const std::string text = line.dump() + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  std::fwrite(text.data(), 1, text.size(), file_);
  ++samples_;
  ++per_topic_[topic];
  const std::string stream = std::string(topic) + " " + writer.str();
  auto it = last_sequence_.find(stream);
  if (it != last_sequence_.end() && sequence > it->second + 1) {
    const auto missing = static_cast<uint64_t>(sequence - it->second - 1);
    gaps_ += missing;
    std::fprintf(stderr, "gazecast-logger: gap on %s: %llu sample(s) missing before #%lld\n", stream.c_str(),
                 static_cast<unsigned long long>(missing), static_cast<long long>(sequence));
  }
  last_sequence_[stream] = sequence;
}

void Recorder::Flush() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::fflush(file_);
}

uint64_t Recorder::Samples() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return samples_;
}

uint64_t Recorder::Gaps() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return gaps_;
}

std::map<std::string, uint64_t> Recorder::PerTopic() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return per_topic_;
}

}  // namespace gazecast::logger
