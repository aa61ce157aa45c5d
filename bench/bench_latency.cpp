// Latency of the service, end to end over DDS on loopback: from the publication of the hand sample that
// completes an input window to the arrival of its forecast, for 1 and 16 devices streaming at once.
// Starts its own gazecast-server (constant velocity baseline unless --model is given).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include "child_process.hpp"
#include "gazecast/cli/program.hpp"
#include "gazecast/data/synth/generator.hpp"
#include "gazecast/dds/endpoints.hpp"
#include "gazecast/dds/topics.hpp"
#include "gazecast_msgs/msg/ForecastPubSubTypes.h"
#include "gazecast_msgs/msg/GazePubSubTypes.h"
#include "gazecast_msgs/msg/HandsPubSubTypes.h"
#include "gazecast_msgs/msg/ObjectsPubSubTypes.h"
#include "schedule.hpp"

namespace gazecast::bench {
namespace {

int64_t StampKey(const builtin_interfaces::msg::Time& t) {
  return int64_t{t.sec()} * 1000000000 + t.nanosec();
}

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())))];
}

struct RunResult {
  int devices = 0;
  std::vector<double> end_to_end, server;
  double seconds = 0.0;
};

class LatencyProbe {
 public:
  explicit LatencyProbe(dds::DdsParticipant& p)
      : hands_(p, topic::kHands, "hands_writer"),
        gaze_(p, topic::kGaze, "gaze_writer"),
        objects_(p, topic::kObjects, "objects_writer"),
        forecasts_(p, topic::kForecast, "forecast_reader",
                   [this](const gazecast_msgs::msg::Forecast& f, const auto&) { OnForecast(f); }) {}

  bool WaitForServer(double seconds) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
      if (hands_.MatchedReaders() > 0 && forecasts_.MatchedWriters() > 0) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }

  RunResult Run(int devices, int wanted, double speed, uint64_t seed) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      result_ = RunResult{};
      result_.devices = devices;
      published_.clear();
    }
    synth::SynthOptions options;
    options.seed = seed;
    std::vector<Trial> trials;
    for (int s = 0; s < 15; ++s)
      for (auto& t : synth::GenerateSubject(s, options)) trials.push_back(std::move(t));
    player::ScheduleOptions schedule;
    schedule.devices = devices;
    schedule.device_prefix = "bench" + std::to_string(devices) + "-";
    schedule.stamp_base = dds::WallClockSeconds();
    const auto events = player::ScheduleTrials(trials, schedule);

    const auto start = std::chrono::steady_clock::now();
    for (const auto& event : events) {
      std::this_thread::sleep_until(start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                std::chrono::duration<double>(event.at / speed)));
      if (auto* h = std::get_if<gazecast_msgs::msg::Hands>(&event.message)) {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          published_[{h->device_id(), StampKey(h->header().stamp())}] = dds::WallClockSeconds();
        }
        hands_.Write(*h);
      } else if (auto* g = std::get_if<gazecast_msgs::msg::Gaze>(&event.message)) {
        gaze_.Write(*g);
      } else {
        objects_.Write(std::get<gazecast_msgs::msg::Objects>(event.message));
      }
      std::lock_guard<std::mutex> lock(mutex_);
      if (static_cast<int>(result_.end_to_end.size()) >= wanted) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    std::lock_guard<std::mutex> lock(mutex_);
    result_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result_;
  }

 private:
  void OnForecast(const gazecast_msgs::msg::Forecast& f) {
    const double now = dds::WallClockSeconds();
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = published_.find({f.device_id(), StampKey(f.header().stamp())});
    if (it == published_.end()) return;  // an earlier run's, kept for late joiners
    result_.end_to_end.push_back(now - it->second);
    result_.server.push_back(f.server_latency());
  }

  dds::TopicWriter<gazecast_msgs::msg::HandsPubSubType> hands_;
  dds::TopicWriter<gazecast_msgs::msg::GazePubSubType> gaze_;
  dds::TopicWriter<gazecast_msgs::msg::ObjectsPubSubType> objects_;
  dds::TopicReader<gazecast_msgs::msg::ForecastPubSubType> forecasts_;
  std::mutex mutex_;
  std::map<std::pair<std::string, int64_t>, double> published_;
  RunResult result_;
};

struct BenchArgs {
  std::string model = "constant-velocity";
  int forecasts = 1000, every = 1, domain = -1;
  double speed = 4.0;
};

int RunBench(const BenchArgs& a) {
  const int wanted = a.forecasts;
  const double speed = a.speed;
  const int domain = a.domain >= 0 ? a.domain : testing::UniqueDomain(17);
  const auto dir = std::filesystem::temp_directory_path() / ("gazecast_bench_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const int every = a.every;
  std::ofstream(dir / "server.json") << "{\"forecast_every_frames\": " << every
                                     << ", \"status_period_s\": 5}";
  testing::ChildProcess server(
      testing::Bin("gazecast-server"),
      {"--config", (dir / "server.json").string(), "--domain", std::to_string(domain), "--model", a.model},
      (dir / "server.txt").string());
  dds::DdsOptions options;
  options.domain_id = domain;
  dds::DdsParticipant participant(options);
  LatencyProbe probe(participant);
  if (!probe.WaitForServer(20)) {
    std::fprintf(stderr, "bench_latency: the server did not come up:\n%s\n", server.Output().c_str());
    return 1;
  }
  std::printf(
      "end-to-end forecast latency over DDS (loopback), model %s, a forecast every %d input frame(s), "
      "playback x%g\n",
      a.model.c_str(), every, speed);
  std::printf("%8s %10s %10s %10s %10s %10s %14s\n", "devices", "forecasts", "p50 ms", "p90 ms", "p99 ms",
              "max ms", "server p50 ms");
  for (int devices : {1, 16}) {
    const RunResult r = probe.Run(devices, wanted, speed, 1);
    std::printf("%8d %10zu %10.2f %10.2f %10.2f %10.2f %14.3f\n", devices, r.end_to_end.size(),
                1e3 * Percentile(r.end_to_end, 0.5), 1e3 * Percentile(r.end_to_end, 0.9),
                1e3 * Percentile(r.end_to_end, 0.99), 1e3 * Percentile(r.end_to_end, 1.0),
                1e3 * Percentile(r.server, 0.5));
    std::fflush(stdout);
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  server.Stop(10);
  std::filesystem::remove_all(dir);
  return 0;
}

}  // namespace
}  // namespace gazecast::bench

int main(int argc, char** argv) {
  gazecast::bench::BenchArgs a;
  CLI::App app{"End-to-end forecast latency over DDS on loopback, against a gazecast-server it starts.",
               "bench_latency"};
  app.add_option("--model", a.model, "the server's predictor: constant-velocity, default or a model file")
      ->capture_default_str();
  app.add_option("--forecasts", a.forecasts, "forecasts measured per row")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--speed", a.speed, "playback speed, 1 = real time")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--every", a.every, "the server forecasts every N input frames")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--domain", a.domain, "DDS domain id (default: one derived from the pid)")
      ->check(CLI::Range(0, 232));
  return gazecast::cli::RunProgram(app, argc, argv, [&] { return gazecast::bench::RunBench(a); });
}
