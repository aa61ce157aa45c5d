// gazecast-status-probe: waits for a fresh rt/gazecast/status (stamped at most --max-age seconds ago, so a
// hung server's old statuses do not count) that lists every --device given, prints it and exits 0; exits 1
// if none arrives within --timeout. The containers' health check (docker/compose.yaml).
//   gazecast-status-probe [--domain N] [--qos FILE] [--timeout S] [--max-age S] [--device ID]...
#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <optional>

#include "example_args.hpp"
#include "gazecast_msgs/msg/StatusPubSubTypes.h"
#include "subscription.hpp"

namespace {

double Seconds(const builtin_interfaces::msg::Time& t) {
  return t.sec() + t.nanosec() * 1e-9;
}

double Now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

bool ListsAll(const gazecast_msgs::msg::Status& s, const std::vector<std::string>& devices) {
  return std::all_of(devices.begin(), devices.end(), [&](const std::string& id) {
    return std::any_of(s.devices().begin(), s.devices().end(),
                       [&](const gazecast_msgs::msg::DeviceStatus& d) { return d.device_id() == id; });
  });
}

void Print(const gazecast_msgs::msg::Status& s, double age) {
  std::printf("status of %s (%.2f s old): model %s, %llu forecasts, %llu rejected, %zu device(s)",
              s.server_id().c_str(), age, s.model_id().c_str(),
              static_cast<unsigned long long>(s.forecasts_published()),
              static_cast<unsigned long long>(s.samples_rejected()), s.devices().size());
  for (const auto& d : s.devices())
    std::printf(", %s %s %llu hands", d.device_id().c_str(), d.state().c_str(),
                static_cast<unsigned long long>(d.hands_accepted()));
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const auto args = gazecast_example::ParseArgs(argc, argv);
    gazecast_example::LoadProfiles(args);
    std::mutex mutex;
    std::condition_variable arrived;
    std::optional<gazecast_msgs::msg::Status> fresh;
    double fresh_age = 0.0;
    gazecast_example::Subscription<gazecast_msgs::msg::StatusPubSubType> subscription(
        args.domain, "rt/gazecast/status", "status_reader", [&](const gazecast_msgs::msg::Status& s) {
          const double age = Now() - Seconds(s.header().stamp());
          if (std::fabs(age) > args.max_age || !ListsAll(s, args.devices)) return;
          std::lock_guard<std::mutex> lock(mutex);
          fresh = s, fresh_age = age;
          arrived.notify_all();
        });
    std::unique_lock<std::mutex> lock(mutex);
    if (!arrived.wait_for(lock, std::chrono::duration<double>(args.timeout),
                          [&] { return fresh.has_value(); })) {
      std::printf(
          "gazecast-status-probe: no status younger than %.1f s listing the %zu device(s) within %.1f s\n",
          args.max_age, args.devices.size(), args.timeout);
      return 1;
    }
    Print(*fresh, fresh_age);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gazecast-status-probe: %s\n", e.what());
    return 2;
  }
}
