// gazecast-forecast-counter: subscribes rt/gazecast/forecast and prints a line per forecast until --count
// have arrived (exit 0) or --timeout seconds have passed (exit 1).
//   gazecast-forecast-counter [--domain N] [--qos FILE] [--count N] [--timeout S]
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <set>

#include "example_args.hpp"
#include "gazecast_msgs/msg/ForecastPubSubTypes.h"
#include "subscription.hpp"

int main(int argc, char** argv) {
  try {
    const auto args = gazecast_example::ParseArgs(argc, argv);
    gazecast_example::LoadProfiles(args);
    std::mutex mutex;
    std::condition_variable arrived;
    int forecasts = 0;
    std::set<std::string> devices;
    gazecast_example::Subscription<gazecast_msgs::msg::ForecastPubSubType> subscription(
        args.domain, "rt/gazecast/forecast", "forecast_reader", [&](const gazecast_msgs::msg::Forecast& f) {
          std::lock_guard<std::mutex> lock(mutex);
          std::printf("%s: %zu frames from %u input frames, target %d (p=%.2f), model %s\n",
                      f.device_id().c_str(), f.frames().size(), f.input_frames(), f.target_object_id(),
                      f.target_probability(), f.model_id().c_str());
          std::fflush(stdout);
          ++forecasts;
          devices.insert(f.device_id());
          arrived.notify_all();
        });
    std::unique_lock<std::mutex> lock(mutex);
    const bool enough = arrived.wait_for(lock, std::chrono::duration<double>(args.timeout),
                                         [&] { return forecasts >= args.count; });
    std::printf("gazecast-forecast-counter: %d forecasts from %zu device(s)\n", forecasts, devices.size());
    return enough ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gazecast-forecast-counter: %s\n", e.what());
    return 2;
  }
}
