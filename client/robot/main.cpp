// gazecast-robot: the assist side. Reads forecasts, decides target, zone entry and time to contact per
// device, prints a line and publishes on rt/gazecast/assist whenever a decision changes.
#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <thread>

#include "assist_decision.hpp"
#include "gazecast/cli_args.hpp"
#include "gazecast/dds/convert.hpp"
#include "gazecast/dds/endpoints.hpp"
#include "gazecast/dds/topics.hpp"
#include "gazecast/stop_signals.hpp"
#include "gazecast_msgs/msg/AssistPubSubTypes.h"
#include "gazecast_msgs/msg/ForecastPubSubTypes.h"
#include "gazecast_msgs/msg/ObjectsPubSubTypes.h"

namespace gazecast::robot {
namespace {

constexpr const char* kUsage =
    "usage: gazecast-robot [--zone-radius M] [--min-probability P] [--duration S] [--until-idle S] [--qos "
    "FILE] "
    "[--domain N]\n"
    "Subscribes rt/gazecast/{forecast,objects}; publishes decisions on rt/gazecast/assist.\n"
    "  --until-idle S  exit S seconds after the last forecast (once one arrived)\n";

int RunRobot(int argc, char** argv) {
  const Args args(argc, argv, {"zone-radius", "min-probability", "duration", "until-idle", "qos", "domain"},
                  {"help"});
  if (args.Has("help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  DecisionOptions options;
  options.zone_radius = args.GetDouble("zone-radius", options.zone_radius);
  options.min_probability = args.GetDouble("min-probability", options.min_probability);
  if (options.zone_radius <= 0) throw std::invalid_argument("--zone-radius must be positive");
  const double duration = args.GetDouble("duration", 0.0), until_idle = args.GetDouble("until-idle", 0.0);

  dds::DdsParticipant participant(dds::DdsOptionsFromArgs(args));
  dds::TopicWriter<gazecast_msgs::msg::AssistPubSubType> assist(participant, topic::kAssist, "assist_writer");

  std::mutex mutex;
  std::map<std::string, std::vector<SceneObject>> scenes;
  std::map<std::string, AssistDecision> decisions;
  uint64_t forecasts = 0, changes = 0;
  auto last_forecast = std::chrono::steady_clock::now();

  dds::TopicReader<gazecast_msgs::msg::ObjectsPubSubType> objects(
      participant, topic::kObjects, "objects_reader", [&](const gazecast_msgs::msg::Objects& m, const auto&) {
        try {
          auto scene = dds::FromObjectsMessage(m);
          std::lock_guard<std::mutex> lock(mutex);
          scenes[m.device_id()] = std::move(scene);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "gazecast-robot: ignoring the scene of '%s': %s\n", m.device_id().c_str(),
                       e.what());
        }
      });
  dds::TopicReader<gazecast_msgs::msg::ForecastPubSubType> forecast_reader(
      participant, topic::kForecast, "forecast_reader",
      [&](const gazecast_msgs::msg::Forecast& f, const auto&) {
        std::lock_guard<std::mutex> lock(mutex);
        ++forecasts;
        last_forecast = std::chrono::steady_clock::now();
        const AssistDecision d = Decide(f, scenes[f.device_id()], options);
        auto it = decisions.find(f.device_id());
        if (it != decisions.end() && it->second.SameAs(d)) return;
        decisions[f.device_id()] = d;
        ++changes;
        std::printf("%s: target %d%s%s, %s zone, contact in %.2f s (p=%.2f, %u input frames, %s)\n",
                    f.device_id().c_str(), d.target_object_id, d.target_label.empty() ? "" : " ",
                    d.target_label.c_str(), d.will_enter_zone ? "enters" : "misses", d.time_to_contact,
                    d.confidence, f.input_frames(), f.model_id().c_str());
        std::fflush(stdout);
        gazecast_msgs::msg::Assist a;
        a.header(f.header());
        a.device_id(f.device_id());
        a.target_object_id(d.target_object_id);
        a.target_label(d.target_label);
        a.will_enter_zone(d.will_enter_zone);
        a.time_to_contact(d.time_to_contact);
        a.confidence(static_cast<float>(d.confidence));
        assist.Write(a);
      });

  const auto& stop = StopRequested();
  const auto start = std::chrono::steady_clock::now();
  while (!stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const auto now = std::chrono::steady_clock::now();
    if (duration > 0 && std::chrono::duration<double>(now - start).count() > duration) break;
    std::lock_guard<std::mutex> lock(mutex);
    if (until_idle > 0 && forecasts > 0 &&
        std::chrono::duration<double>(now - last_forecast).count() > until_idle)
      break;
  }
  assist.WaitForAcknowledgments(2.0);
  std::lock_guard<std::mutex> lock(mutex);
  std::printf("gazecast-robot: %llu forecasts, %llu decision changes, %zu device(s)\n",
              static_cast<unsigned long long>(forecasts), static_cast<unsigned long long>(changes),
              decisions.size());
  return 0;
}

}  // namespace
}  // namespace gazecast::robot

int main(int argc, char** argv) {
  return gazecast::RunProgram("gazecast-robot", [&] { return gazecast::robot::RunRobot(argc, argv); });
}
