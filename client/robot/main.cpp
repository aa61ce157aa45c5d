// gazecast-robot: the assist side. Reads forecasts, decides target, zone entry and time to contact per
// device, prints a line and publishes on rt/gazecast/assist whenever a decision changes.
#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <thread>

#include "assist_decision.hpp"
#include "gazecast/cli/dds_options.hpp"
#include "gazecast/cli/program.hpp"
#include "gazecast/cli/stop_signals.hpp"
#include "gazecast/dds/convert.hpp"
#include "gazecast/dds/endpoints.hpp"
#include "gazecast/dds/topics.hpp"
#include "gazecast_msgs/msg/AssistPubSubTypes.h"
#include "gazecast_msgs/msg/ForecastPubSubTypes.h"
#include "gazecast_msgs/msg/ObjectsPubSubTypes.h"

namespace gazecast::robot {
namespace {

struct RobotArgs {
  DecisionOptions decision;
  double duration = 0.0, until_idle = 0.0;
  dds::DdsOptions dds;
};

int RunRobot(const RobotArgs& a) {
  const DecisionOptions& options = a.decision;
  const double duration = a.duration, until_idle = a.until_idle;
  dds::DdsParticipant participant(a.dds);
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

  const auto& stop = cli::StopRequested();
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
  using namespace gazecast;
  robot::RobotArgs a;
  CLI::App app{"Subscribes rt/gazecast/{forecast,objects}; publishes decisions on rt/gazecast/assist.",
               "gazecast-robot"};
  app.add_option("--zone-radius", a.decision.zone_radius, "target zone radius around the object's shape (m)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--min-probability", a.decision.min_probability, "below this the forecast names no target")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--duration", a.duration, "stop after S seconds (0: until SIGINT or SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--until-idle", a.until_idle, "exit S seconds after the last forecast (once one arrived)")
      ->check(CLI::NonNegativeNumber);
  cli::AddDdsOptions(app, &a.dds, "robot");
  return cli::RunProgram(app, argc, argv, [&] { return robot::RunRobot(a); });
}
