// Writes every sample as one JSON line with its receive time, and watches each writer's sequence numbers
// for gaps (a reliable stream should have none).
#pragma once

#include <cstdio>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>

namespace gazecast::logger {

class Recorder {
 public:
  explicit Recorder(const std::string& path);
  ~Recorder();

  void Record(const char* topic, const nlohmann::json& sample,
              const eprosima::fastdds::dds::SampleInfo& info);
  void Flush();

  uint64_t Samples() const;
  uint64_t Gaps() const;  // samples missing between ones received, over all writers
  std::map<std::string, uint64_t> PerTopic() const;

 private:
  mutable std::mutex mutex_;
  std::FILE* file_ = nullptr;
  std::string path_;
  std::map<std::string, int64_t> last_sequence_;  // per topic and writer
  std::map<std::string, uint64_t> per_topic_;
  uint64_t samples_ = 0, gaps_ = 0;
};

}  // namespace gazecast::logger
