// Latency of the service, end to end over DDS on loopback: from the publication of the hand sample that
// completes an input window to the arrival of its forecast, for each device count of --devices streaming at
// once. Starts its own gazecast-server (constant velocity baseline unless --model is given). Per row, from
// the server's status: forecasts due, superseded, and skipped (due, neither superseded nor received).
// Each row plays for at least --min-seconds and until --forecasts are measured; the forecasts of hands
// samples published in its first --warm-up seconds (devices joining, sessions starting) are received and
// accounted for but not in the latency percentiles. The forecasts are read by a participant of their own
// (--subscriber own), as a client has its own, or by the one that writes the sensor streams. Each row also
// gives the p99 of each stage, by the samples' DDS source and reception timestamps (one clock, as on
// loopback; the server stamps each forecast with the clock reading its server_latency ends at): "in", from
// the hand sample's publication to the server's listener taking it; the server's own time (to its write of
// the forecast, the wait for other workers' writes included); "out", from that write to the subscriber's
// reception (serialisation, transport). Percentiles of stages do not add up to the end-to-end one;
// --stages FILE writes each measured forecast's four times.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include <nlohmann/json.hpp>
#include "child_process.hpp"
#include "gazecast/cli/program.hpp"
#include "gazecast/data/synth/generator.hpp"
#include "gazecast/dds/endpoints.hpp"
#include "gazecast/dds/topics.hpp"
#include "gazecast_msgs/msg/ForecastPubSubTypes.h"
#include "gazecast_msgs/msg/GazePubSubTypes.h"
#include "gazecast_msgs/msg/HandsPubSubTypes.h"
#include "gazecast_msgs/msg/ObjectsPubSubTypes.h"
#include "gazecast_msgs/msg/StatusPubSubTypes.h"
#include "schedule.hpp"

namespace gazecast::bench {
namespace {

// What "served in real time" asks of a row (the "100 devices in real time" plus its 50 ms line).
constexpr const char* kRealTime = "p99 <= 50 ms, nothing skipped, superseded <= 1 % of due";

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
  // After the warm-up: end to end, and its stages "in", server and "out" (defined at the top of the file).
  std::vector<double> end_to_end, input, server, output;
  uint64_t received = 0;  // every forecast of this row, warm-up included
  double seconds = 0.0;
  uint64_t due = 0, superseded = 0, skipped = 0;
};

struct RowLength {
  int forecasts = 1000;     // measured, at least
  double min_seconds = 10;  // played, at least
  double warm_up_s = 3;     // not measured
};

// The server's counters from its newest status, and how many statuses have come.
struct ServerCounts {
  uint64_t statuses = 0, due = 0, superseded = 0;
};

// The devices' sensor streams go out through `sensors`; forecasts and statuses come in through `client`,
// which may be the same participant.
class LatencyProbe {
 public:
  LatencyProbe(dds::DdsParticipant& sensors, dds::DdsParticipant& client)
      : hands_(sensors, topic::kHands, "hands_writer"),
        gaze_(sensors, topic::kGaze, "gaze_writer"),
        objects_(sensors, topic::kObjects, "objects_writer"),
        forecasts_(client, topic::kForecast, "forecast_reader",
                   [this](const gazecast_msgs::msg::Forecast& f, const auto& info) { OnForecast(f, info); }),
        status_(client, topic::kStatus, "status_reader",
                [this](const gazecast_msgs::msg::Status& s, const auto&) {
                  std::lock_guard<std::mutex> lock(mutex_);
                  ++counts_.statuses;
                  counts_.due = s.forecasts_due();
                  counts_.superseded = s.forecasts_superseded();
                }) {}

  bool WaitForServer(double seconds) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
      if (hands_.MatchedReaders() > 0 && forecasts_.MatchedWriters() > 0) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }

  // `independent_clocks`: the devices' camera ticks spread evenly over a frame period, else all at once.
  RunResult Run(int devices, const RowLength& length, double speed, bool independent_clocks, uint64_t seed) {
    const ServerCounts before = Settled();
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
    schedule.start_spread_s = independent_clocks ? 1.0 / trials.front().frame_rate : 0.0;
    schedule.stamp_base = dds::WallClockSeconds();
    const auto events = player::ScheduleTrials(trials, schedule);

    const auto start = std::chrono::steady_clock::now();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      measure_from_ = dds::WallClockSeconds() + length.warm_up_s;
    }
    const auto min_end = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                     std::chrono::duration<double>(length.warm_up_s + length.min_seconds));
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
      if (static_cast<int>(result_.end_to_end.size()) >= length.forecasts &&
          std::chrono::steady_clock::now() >= min_end)
        break;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const ServerCounts after = Settled();
    std::lock_guard<std::mutex> lock(mutex_);
    result_.seconds = seconds;
    result_.due = after.due - before.due;
    result_.superseded = after.superseded - before.superseded;
    const uint64_t accounted = result_.superseded + result_.received;
    result_.skipped = result_.due > accounted ? result_.due - accounted : 0;
    return result_;
  }

  // The counters once the server has finished what it was sent: two statuses after the same count of due
  // forecasts (a status comes every 0.25 s).
  ServerCounts Settled() {
    ServerCounts last{};
    int unchanged = 0;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    uint64_t seen = 0;
    while (unchanged < 2 && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      std::lock_guard<std::mutex> lock(mutex_);
      if (counts_.statuses == seen) continue;
      seen = counts_.statuses;
      unchanged = counts_.due == last.due ? unchanged + 1 : 0;
      last = counts_;
    }
    return last;
  }

 private:
  void OnForecast(const gazecast_msgs::msg::Forecast& f, const eprosima::fastdds::dds::SampleInfo& info) {
    const double now = dds::WallClockSeconds();
    const double written = 1e-9 * static_cast<double>(info.source_timestamp.to_ns());
    const double received = 1e-9 * static_cast<double>(info.reception_timestamp.to_ns());
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = published_.find({f.device_id(), StampKey(f.header().stamp())});
    if (it == published_.end()) return;  // an earlier run's, kept for late joiners
    ++result_.received;
    if (it->second < measure_from_) return;
    result_.end_to_end.push_back(now - it->second);
    result_.input.push_back(written - f.server_latency() - it->second);
    result_.server.push_back(f.server_latency());
    result_.output.push_back(received - written);
  }

  // What the readers' callbacks touch comes first, so that it outlives them.
  std::mutex mutex_;
  ServerCounts counts_;
  std::map<std::pair<std::string, int64_t>, double> published_;
  double measure_from_ = 0;  // wall clock: hands published before it are the warm-up
  RunResult result_;
  dds::TopicWriter<gazecast_msgs::msg::HandsPubSubType> hands_;
  dds::TopicWriter<gazecast_msgs::msg::GazePubSubType> gaze_;
  dds::TopicWriter<gazecast_msgs::msg::ObjectsPubSubType> objects_;
  dds::TopicReader<gazecast_msgs::msg::ForecastPubSubType> forecasts_;
  dds::TopicReader<gazecast_msgs::msg::StatusPubSubType> status_;
};

struct BenchArgs {
  std::string model = "constant-velocity";
  RowLength length;
  int every = 1, domain = -1, batch = 16;
  double speed = 4.0;
  std::vector<int> devices = {1, 16};
  std::string clocks = "aligned";  // or "independent": the devices' camera ticks spread over a frame period
  std::string subscriber = "own";  // or "shared": the forecasts' reader in the sensors' participant
  std::string json_file;
  std::string stages_file;  // every measured forecast's end to end and stages, as CSV
};

int RunBench(const BenchArgs& a) {
  const double speed = a.speed;
  const int domain = a.domain >= 0 ? a.domain : testing::UniqueDomain(17);
  const auto dir = std::filesystem::temp_directory_path() / ("gazecast_bench_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const int every = a.every;
  std::ofstream(dir / "server.json") << "{\"forecast_every_frames\": " << every
                                     << ", \"max_forecast_batch\": " << a.batch
                                     << ", \"max_devices\": 10000}";
  testing::ChildProcess server(
      testing::Bin("gazecast-server"),
      {"--config", (dir / "server.json").string(), "--domain", std::to_string(domain), "--model", a.model},
      (dir / "server.txt").string());
  dds::DdsOptions options;
  options.domain_id = domain;
  dds::DdsParticipant sensors(options);
  std::optional<dds::DdsParticipant> client;
  if (a.subscriber == "own") client.emplace(options);
  LatencyProbe probe(sensors, client ? *client : sensors);
  if (!probe.WaitForServer(20)) {
    std::fprintf(stderr, "bench_latency: the server did not come up:\n%s\n", server.Output().c_str());
    return 1;
  }
  std::printf(
      "end-to-end forecast latency over DDS (loopback), model %s, a forecast every %d input frame(s), "
      "playback x%g, %s camera clocks, batches of at most %d, the subscriber's participant: %s\n",
      a.model.c_str(), every, speed, a.clocks.c_str(), a.batch, a.subscriber.c_str());
  std::printf("%8s %8s %10s %10s %10s %10s %10s %10s %10s %8s %14s %14s %12s %12s\n", "devices", "due",
              "received", "measured", "superseded", "skipped", "p50 ms", "p90 ms", "p99 ms", "max ms",
              "server p50 ms", "server p99 ms", "in p99 ms", "out p99 ms");
  nlohmann::json rows = nlohmann::json::array();
  int most_in_real_time = 0;
  std::ofstream stages;
  if (!a.stages_file.empty()) {
    stages.open(a.stages_file);
    stages << "devices,end_to_end_ms,in_ms,server_ms,out_ms\n";
  }
  for (int devices : a.devices) {
    const RunResult r = probe.Run(devices, a.length, speed, a.clocks == "independent", 1);
    const double p50 = 1e3 * Percentile(r.end_to_end, 0.5), p99 = 1e3 * Percentile(r.end_to_end, 0.99);
    const double server_p50 = 1e3 * Percentile(r.server, 0.5), server_p99 = 1e3 * Percentile(r.server, 0.99);
    const double input_p99 = 1e3 * Percentile(r.input, 0.99), output_p99 = 1e3 * Percentile(r.output, 0.99);
    std::printf(
        "%8d %8llu %10llu %10zu %10llu %10llu %10.2f %10.2f %10.2f %8.2f %14.3f %14.3f %12.3f %12.3f\n",
        devices, static_cast<unsigned long long>(r.due), static_cast<unsigned long long>(r.received),
        r.end_to_end.size(), static_cast<unsigned long long>(r.superseded),
        static_cast<unsigned long long>(r.skipped), p50, 1e3 * Percentile(r.end_to_end, 0.9), p99,
        1e3 * Percentile(r.end_to_end, 1.0), server_p50, server_p99, input_p99, output_p99);
    std::fflush(stdout);
    for (size_t i = 0; stages.is_open() && i < r.end_to_end.size(); ++i)
      stages << devices << ',' << 1e3 * r.end_to_end[i] << ',' << 1e3 * r.input[i] << ',' << 1e3 * r.server[i]
             << ',' << 1e3 * r.output[i] << '\n';
    rows.push_back({{"devices", devices},
                    {"due", r.due},
                    {"received", r.received},
                    {"forecasts", r.end_to_end.size()},
                    {"p50_ms", p50},
                    {"p99_ms", p99},
                    {"superseded", r.superseded},
                    {"skipped", r.skipped},
                    {"server_p50_ms", server_p50},
                    {"server_p99_ms", server_p99},
                    {"input_p99_ms", input_p99},
                    {"output_p99_ms", output_p99},
                    {"seconds", r.seconds}});
    const bool in_real_time =
        p99 <= 50.0 && r.skipped == 0 && 100 * r.superseded <= r.due && !r.end_to_end.empty();
    if (speed == 1.0 && in_real_time) most_in_real_time = std::max(most_in_real_time, devices);
  }
  if (speed == 1.0)
    std::printf("most devices served in real time (%s): %d (of those tried)\n", kRealTime, most_in_real_time);
  if (!a.json_file.empty()) {
    std::ofstream(a.json_file) << nlohmann::json{{"model", a.model},
                                                 {"every", every},
                                                 {"speed", speed},
                                                 {"clocks", a.clocks},
                                                 {"max_forecast_batch", a.batch},
                                                 {"subscriber", a.subscriber},
                                                 {"rows", rows},
                                                 {"real_time", kRealTime},
                                                 {"most_devices_in_real_time", most_in_real_time}}
                                      .dump(2)
                               << "\n";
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
  app.add_option("--forecasts", a.length.forecasts, "forecasts measured per row, at least")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--min-seconds", a.length.min_seconds, "each row plays at least S s after its warm-up")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--warm-up", a.length.warm_up_s, "the first S s of a row are not measured")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--speed", a.speed, "playback speed, 1 = real time")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--every", a.every, "the server forecasts every N input frames")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--domain", a.domain, "DDS domain id (default: one derived from the pid)")
      ->check(CLI::Range(0, 232));
  app.add_option("--devices", a.devices, "device counts, one row each, e.g. 1,16,100")
      ->delimiter(',')
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  app.add_option("--clocks", a.clocks,
                 "aligned: every device's camera ticks at the same instant (the worst case); independent: "
                 "the ticks spread evenly over a frame period")
      ->check(CLI::IsMember({"aligned", "independent"}))
      ->capture_default_str();
  app.add_option("--batch", a.batch, "the server's max_forecast_batch: forecasts a worker computes together")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  app.add_option("--subscriber", a.subscriber,
                 "own: forecasts are read by a participant of their own, as a client has its own; "
                 "shared: by the participant that writes the sensor streams")
      ->check(CLI::IsMember({"own", "shared"}))
      ->capture_default_str();
  app.add_option("--json", a.json_file, "also write the rows to FILE as JSON");
  app.add_option(
      "--stages", a.stages_file,
      "also write every measured forecast's end-to-end time and stages (in, server, out; ms) to FILE "
      "as CSV");
  return gazecast::cli::RunProgram(app, argc, argv, [&] { return gazecast::bench::RunBench(a); });
}
