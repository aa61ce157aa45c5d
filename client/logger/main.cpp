// gazecast-logger: records every gazecast topic, one JSON line per sample; lossless (reliable, deep
// history) and reporting any gap it sees; flushes and summarises on SIGINT, SIGTERM, --duration or
// --until-idle. Its files replay through gazecast-player --recording.
#include <chrono>
#include <cstdio>
#include <thread>

#include "gazecast/cli_args.hpp"
#include "gazecast/dds/endpoints.hpp"
#include "gazecast/dds/message_json.hpp"
#include "gazecast/dds/topics.hpp"
#include "gazecast/stop_signals.hpp"
#include "gazecast_msgs/msg/AssistPubSubTypes.h"
#include "gazecast_msgs/msg/ForecastPubSubTypes.h"
#include "gazecast_msgs/msg/GazePubSubTypes.h"
#include "gazecast_msgs/msg/HandsPubSubTypes.h"
#include "gazecast_msgs/msg/ObjectsPubSubTypes.h"
#include "gazecast_msgs/msg/StatusPubSubTypes.h"
#include "recorder.hpp"

namespace gazecast::logger {
namespace {

constexpr const char* kUsage =
    "usage: gazecast-logger --out FILE.jsonl [--duration S] [--until-idle S] [--qos FILE] [--domain N]\n"
    "Records rt/gazecast/{hands,gaze,objects,forecast,status,assist}, one JSON line per sample.\n"
    "  --until-idle S  stop S seconds after the last sample (once one arrived)\n";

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

int RunLogger(int argc, char** argv) {
  const Args args(argc, argv, {"out", "duration", "until-idle", "qos", "domain"}, {"help"});
  if (args.Has("help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  Recorder recorder(args.Require("out"));
  const double duration = args.GetDouble("duration", 0.0), until_idle = args.GetDouble("until-idle", 0.0);
  dds::DdsParticipant participant(dds::DdsOptionsFromArgs(args));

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

  const auto& stop = StopRequested();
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
  std::printf(" -> %s\n", args.Require("out").c_str());
  return recorder.Gaps() == 0 ? 0 : 3;
}

}  // namespace
}  // namespace gazecast::logger

int main(int argc, char** argv) {
  return gazecast::RunProgram("gazecast-logger", [&] { return gazecast::logger::RunLogger(argc, argv); });
}
