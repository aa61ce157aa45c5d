// The machine's own pauses: one thread per core reads the clock in a loop and counts the gaps in which it
// did not run (another task, an interrupt, or the hypervisor had its CPU). Nothing else should run; the
// gaps are the floor under any latency tail measured on this machine (README "Performance").
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "gazecast/cli/program.hpp"

namespace gazecast::bench {
namespace {

constexpr double kThresholdsMs[] = {0.5, 1.0, 2.0, 5.0};

struct PauseCounts {
  std::vector<long> over;  // gaps longer than each of kThresholdsMs
  double longest_ms = 0.0;
  double paused_ms = 0.0;  // in gaps over the first threshold
};

PauseCounts Watch(double seconds) {
  using Clock = std::chrono::steady_clock;
  PauseCounts counts;
  counts.over.assign(std::size(kThresholdsMs), 0);
  const Clock::time_point start = Clock::now();
  const Clock::time_point end =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  Clock::time_point last = start;
  while (last < end) {
    const Clock::time_point now = Clock::now();
    const double gap_ms = std::chrono::duration<double, std::milli>(now - last).count();
    last = now;
    if (gap_ms <= kThresholdsMs[0]) continue;
    counts.paused_ms += gap_ms;
    counts.longest_ms = std::max(counts.longest_ms, gap_ms);
    for (size_t k = 0; k < std::size(kThresholdsMs); ++k) counts.over[k] += gap_ms > kThresholdsMs[k];
  }
  return counts;
}

struct PausesArgs {
  double seconds = 20.0;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string json_file;
};

int Run(const PausesArgs& a) {
  std::vector<PauseCounts> counts(static_cast<size_t>(a.threads));
  std::vector<std::thread> watchers;
  for (int t = 0; t < a.threads; ++t)
    watchers.emplace_back([&, t] { counts[static_cast<size_t>(t)] = Watch(a.seconds); });
  for (std::thread& w : watchers) w.join();

  std::printf("%d watching threads, %.0f s each; gaps in which a thread did not run:\n", a.threads,
              a.seconds);
  std::printf("thread   >0.5 ms    >1 ms    >2 ms    >5 ms   longest ms   paused %%\n");
  nlohmann::json rows = nlohmann::json::array();
  for (int t = 0; t < a.threads; ++t) {
    const PauseCounts& c = counts[static_cast<size_t>(t)];
    const double paused_share = c.paused_ms / (a.seconds * 1e3);
    std::printf("%6d %9ld %8ld %8ld %8ld %12.2f %10.2f\n", t, c.over[0], c.over[1], c.over[2], c.over[3],
                c.longest_ms, 100.0 * paused_share);
    rows.push_back({{"thread", t},
                    {"over_0_5_ms", c.over[0]},
                    {"over_1_ms", c.over[1]},
                    {"over_2_ms", c.over[2]},
                    {"over_5_ms", c.over[3]},
                    {"longest_ms", c.longest_ms},
                    {"paused_share", paused_share}});
  }
  if (!a.json_file.empty()) {
    std::ofstream out(a.json_file);
    out << nlohmann::json{{"seconds", a.seconds}, {"rows", rows}}.dump(2) << "\n";
    if (!out) throw std::runtime_error("cannot write " + a.json_file);
  }
  return 0;
}

}  // namespace
}  // namespace gazecast::bench

int main(int argc, char** argv) {
  gazecast::bench::PausesArgs a;
  CLI::App app{"How long this machine pauses a running thread: the floor under a latency tail.",
               "bench_pauses"};
  app.add_option("--seconds", a.seconds, "how long each thread watches")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  app.add_option("--threads", a.threads, "watching threads (default: one per core)")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  app.add_option("--json", a.json_file, "also write the rows to FILE as JSON");
  return gazecast::cli::RunProgram(app, argc, argv, [&] { return gazecast::bench::Run(a); });
}
