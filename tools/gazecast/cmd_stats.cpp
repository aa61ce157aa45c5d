#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "gazecast/core/trial_io.hpp"
#include "gazecast/data/dataset_stats.hpp"

namespace gazecast::tool {
namespace {

struct StatsArgs {
  std::string dir;
  bool json = false;
};

void PrintRange(const char* name, const Range& r, const char* unit) {
  std::printf("  %-24s median %7.3f  min %7.3f  max %7.3f %s (n=%zu)\n", name, r.median, r.min, r.max, unit,
              r.count);
}

int Stats(const StatsArgs& a) {
  const DatasetSummary s = SummariseDataset(LoadDataset(a.dir));
  if (a.json) {
    std::printf("%s\n", SummaryToJson(s).dump(2).c_str());
    return 0;
  }
  std::printf("%zu trials, %zu subjects, %zu frames\n", s.trials, s.subjects, s.frames);
  for (const auto& [motion, n] : s.trials_per_motion) std::printf("  %-24s %zu trials\n", motion.c_str(), n);
  for (const auto& [source, n] : s.trials_per_source)
    std::printf("  source %-17s %zu trials\n", source.c_str(), n);
  PrintRange("reach duration", s.reach_duration, "s");
  PrintRange("peak wrist speed", s.peak_wrist_speed, "m/s");
  PrintRange("gaze lead", s.gaze_lead, "s");
  PrintRange("gaze on target to onset", s.gaze_to_onset, "s");
  std::printf("  reaches to an unseen target: %zu\n", s.reaches_without_gaze);
  PrintRange("  gaze arrives after onset", s.gaze_after_onset, "s");
  PrintRange("velocity peak at", s.peak_fraction, "of reach");
  PrintRange("path bow", s.path_bow, "m");
  PrintRange("wrist height at onset", s.rest_height, "m");
  PrintRange("bone length spread", s.bone_length_spread, "m");
  PrintRange("widest grip at", s.aperture_peak_fraction, "of reach");
  std::printf("  hands tracked %.1f %%, gaze valid %.1f %%\n", 100 * s.tracked_fraction,
              100 * s.gaze_valid_fraction);
  return 0;
}

}  // namespace

Command AddStats(CLI::App& tool) {
  auto a = std::make_shared<StatsArgs>();
  CLI::App* app = tool.add_subcommand("stats", "Summarises the trials of a data set folder.");
  app->add_option("DIR", a->dir, "data set folder")->required()->check(CLI::ExistingDirectory);
  app->add_flag("--json", a->json, "print the summary as JSON");
  return {app, [a](const std::string&) { return Stats(*a); }};
}

}  // namespace gazecast::tool
