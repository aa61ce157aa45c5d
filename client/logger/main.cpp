// gazecast-logger: records every gazecast topic, one JSON line per sample; lossless (reliable, deep
// history) and reporting any gap it sees; flushes and summarises on SIGINT, SIGTERM, --duration or
// --until-idle. Its files replay through gazecast-player --recording.
#include <chrono>
#include <cstdio>
#include <thread>

#include "gazecast/cli/dds_options.hpp"
#include "gazecast/cli/program.hpp"
#include "gazecast/cli/stop_signals.hpp"
#include "gazecast/dds/endpoints.hpp"
#include "gazecast/dds/message_json.hpp"
#include "gazecast/dds/topics.hpp"
#include "gazecast_msgs/msg/AssistPubSubTypes.h"
#include "gazecast_msgs/msg/ForecastPubSubTypes.h"
#include "gazecast_msgs/msg/GazePubSubTypes.h"
#include "gazecast_msgs/msg/HandsPubSubTypes.h"
#include "gazecast_msgs/msg/ObjectsPubSubTypes.h"
#include "gazecast_msgs/msg/StatusPubSubTypes.h"
#include "recorder.hpp"

namespace gazecast::logger {
namespace {

struct LoggerArgs {
  std::string out;
  double duration = 0.0, until_idle = 0.0;
  dds::DdsOptions dds;
};

template <class PubSubType>
std::unique_ptr<dds::TopicReader<PubSubType>> Subscribe(dds::DdsParticipant& p, Recorder& recorder,
                                                        const char* topic_name, const char* label,
                                                        const char* profile,
                                                        std::atomic<int64_t>& last_sample_ms) {
  return std::make_unique<dds::TopicReader<PubSubType>>(
      p, topic_name, profile, [&recorder, label, &last_sample_ms](const auto& message, const auto& info) {
        recorder.Record(label, dds::ToJson(message), info);
        last_sample_ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                             std::chrono::steady_clock::now().time_since_epoch())
                             .count();
      });
}

int RunLogger(const LoggerArgs& a) {
  Recorder recorder(a.out);
  const double duration = a.duration, until_idle = a.until_idle;
  dds::DdsParticipant participant(a.dds);

  std::atomic<int64_t> last_sample_ms{0};
  auto hands = Subscribe<gazecast_msgs::msg::HandsPubSubType>(participant, recorder, topic::kHands, "hands",
                                                              "logger_stream_reader", last_sample_ms);
  auto gaze = Subscribe<gazecast_msgs::msg::GazePubSubType>(participant, recorder, topic::kGaze, "gaze",
                                                            "logger_stream_reader", last_sample_ms);
  auto objects = Subscribe<gazecast_msgs::msg::ObjectsPubSubType>(
      participant, recorder, topic::kObjects, "objects", "logger_latched_reader", last_sample_ms);
  auto forecast = Subscribe<gazecast_msgs::msg::ForecastPubSubType>(
      participant, recorder, topic::kForecast, "forecast", "logger_latched_reader", last_sample_ms);
  auto status = Subscribe<gazecast_msgs::msg::StatusPubSubType>(
      participant, recorder, topic::kStatus, "status", "logger_latched_reader", last_sample_ms);
  auto assist = Subscribe<gazecast_msgs::msg::AssistPubSubType>(
      participant, recorder, topic::kAssist, "assist", "logger_latched_reader", last_sample_ms);

  const auto& stop = cli::StopRequested();
  const auto start = std::chrono::steady_clock::now();
  auto last_flush = start;
  while (!stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const auto now = std::chrono::steady_clock::now();
    if (now - last_flush > std::chrono::seconds(1)) recorder.Flush(), last_flush = now;
    if (duration > 0 && std::chrono::duration<double>(now - start).count() > duration) break;
    const int64_t now_ms =
        std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count();
    if (until_idle > 0 && last_sample_ms > 0 && (now_ms - last_sample_ms) / 1000.0 > until_idle) break;
  }
  hands.reset(), gaze.reset(), objects.reset(), forecast.reset(), status.reset(), assist.reset();
  recorder.Flush();
  std::printf("gazecast-logger: %llu samples, %llu gaps", static_cast<unsigned long long>(recorder.Samples()),
              static_cast<unsigned long long>(recorder.Gaps()));
  for (const auto& [topic, n] : recorder.PerTopic())
    std::printf(", %s %llu", topic.c_str(), static_cast<unsigned long long>(n));
  std::printf(" -> %s\n", a.out.c_str());
  return recorder.Gaps() == 0 ? 0 : 3;
}

}  // namespace
}  // namespace gazecast::logger

int main(int argc, char** argv) {
  using namespace gazecast;
  logger::LoggerArgs a;
  CLI::App app{
      "Records rt/gazecast/{hands,gaze,objects,forecast,status,assist}, one JSON line per sample. Exits 3 "
      "if it saw a gap in any stream.",
      "gazecast-logger"};
  app.add_option("--out", a.out, "the recording (JSON lines)")->required();
  app.add_option("--duration", a.duration, "stop after S seconds (0: until SIGINT or SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--until-idle", a.until_idle, "stop S seconds after the last sample (once one arrived)")
      ->check(CLI::NonNegativeNumber);
  cli::AddDdsOptions(app, &a.dds, "logger");
  return cli::RunProgram(app, argc, argv, [&] { return logger::RunLogger(a); });
}
