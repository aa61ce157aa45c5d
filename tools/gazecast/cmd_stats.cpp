#include <cstdio>

#include "gazecast/cli_args.hpp"
#include "commands.hpp"
#include "gazecast/dataset_stats.hpp"
#include "gazecast/trial_io.hpp"

namespace gazecast::cli {
namespace {

void PrintRange(const char* name, const Range& r, const char* unit) {
  std::printf("  %-24s median %7.3f  min %7.3f  max %7.3f %s (n=%zu)\n", name, r.median, r.min, r.max, unit,
              r.count);
}

}  // namespace

int RunStats(int argc, char** argv) {
  const Args args(argc, argv, {}, {"help", "json"});
  if (args.Has("help") || args.Positional().size() != 1) {
    std::printf("usage: gazecast stats DIR [--json]\nSummarises the trials of a data set folder.\n");
    return args.Has("help") ? 0 : 2;
  }
  const DatasetSummary s = SummariseDataset(LoadDataset(args.Positional()[0]));
  if (args.Has("json")) {
    std::printf("%s\n", SummaryToJson(s).dump(2).c_str());
    return 0;
  }
  std::printf("%zu trials, %zu subjects, %zu frames\n", s.trials, s.subjects, s.frames);
  for (const auto& [motion, n] : s.trials_per_motion) std::printf("  %-24s %zu trials\n", motion.c_str(), n);
  PrintRange("reach duration", s.reach_duration, "s");
  PrintRange("peak wrist speed", s.peak_wrist_speed, "m/s");
  PrintRange("gaze lead", s.gaze_lead, "s");
  PrintRange("gaze on target to onset", s.gaze_to_onset, "s");
  std::printf("  reaches to an unseen target: %zu\n", s.reaches_without_gaze);
  PrintRange("bone length spread", s.bone_length_spread, "m");
  PrintRange("widest grip at", s.aperture_peak_fraction, "of reach");
  std::printf("  hands tracked %.1f %%, gaze valid %.1f %%\n", 100 * s.tracked_fraction,
              100 * s.gaze_valid_fraction);
  return 0;
}

}  // namespace gazecast::cli
