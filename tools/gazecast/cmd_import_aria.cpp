// gazecast import-aria: Project Aria MPS outputs + an annotation -> one trial file.
#include <cstdio>
#include <string>

#include "gazecast/cli_args.hpp"
#include "commands.hpp"
#include "gazecast/aria/importer.hpp"
#include "gazecast/trial_io.hpp"

namespace gazecast::cli {
namespace {

constexpr const char* kUsage = R"(usage: gazecast import-aria --annotation FILE --out FILE
           [--mps DIR] [--gaze FILE] [--hands FILE] [--wrist-palm FILE] [--trajectory FILE]
           [--strict] [--device-is-world] [--max-gaze-gap S] [--max-hand-gap S] [--gaze-depth M]

Converts Project Aria MPS outputs into a gazecast trial (docs/aria-import.md).
  --mps DIR           MPS output folder: eye_gaze/, hand_tracking/, slam/ (or trajectory/) are searched;
                      --gaze/--hands/--wrist-palm/--trajectory override what is found there
  --gaze FILE         eye gaze CSV (any of the three MPS layouts)
  --hands FILE        hand_tracking_results.csv (v1 or v2), required
  --wrist-palm FILE   wrist_and_palm_poses.csv (v1 or v2), read and checked
  --trajectory FILE   closed_loop_trajectory.csv, required unless --device-is-world
  --annotation FILE   the trial annotation JSON (subject, motion, objects, targets, contact)
  --out FILE          the trial file to write (*.trial.json)
  --strict            stop at the first malformed row instead of skipping it
  --device-is-world   no trajectory: keep everything in the device frame
  --max-gaze-gap S    largest gaze sample gap bridged by interpolation (default 0.2 s)
  --max-hand-gap S    the same for hand samples when resampling (default 0.2 s)
  --gaze-depth M      depth for gaze samples without one (default 1.0 m)
)";

double Percent(size_t part, size_t whole) {
  return whole ? 100.0 * part / whole : 0.0;
}

}  // namespace

int RunImportAria(int argc, char** argv) {
  const Args args(argc, argv,
                  {"mps", "gaze", "hands", "wrist-palm", "trajectory", "annotation", "out", "max-gaze-gap",
                   "max-hand-gap", "gaze-depth"},
                  {"help", "strict", "device-is-world"});
  if (args.Has("help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (!args.Positional().empty())
    throw std::invalid_argument("unexpected argument '" + args.Positional()[0] + "'");

  aria::AriaInputPaths paths;
  if (args.Has("mps")) paths = aria::FindMpsFiles(args.Require("mps"));
  paths.eye_gaze = args.Get("gaze", paths.eye_gaze);
  paths.hand_tracking = args.Get("hands", paths.hand_tracking);
  paths.wrist_and_palm = args.Get("wrist-palm", paths.wrist_and_palm);
  paths.trajectory = args.Get("trajectory", paths.trajectory);
  paths.annotation = args.Require("annotation");
  const std::string out = args.Require("out");

  aria::ImportOptions options;
  options.bad_rows = args.Has("strict") ? aria::BadRowPolicy::kFail : aria::BadRowPolicy::kSkip;
  options.device_is_world = args.Has("device-is-world");
  if (options.device_is_world && !args.Has("trajectory")) paths.trajectory.clear();
  options.max_gaze_gap_s = args.GetDouble("max-gaze-gap", options.max_gaze_gap_s);
  options.max_hand_gap_s = args.GetDouble("max-hand-gap", options.max_hand_gap_s);
  options.default_gaze_depth_m = args.GetDouble("gaze-depth", options.default_gaze_depth_m);
  if (!(options.max_gaze_gap_s > 0 && options.max_hand_gap_s > 0 && options.default_gaze_depth_m > 0))
    throw std::invalid_argument("--max-gaze-gap, --max-hand-gap and --gaze-depth must be positive");

  const aria::ImportResult result = aria::ImportAria(paths, options);
  WriteTrial(result.trial, out);

  const aria::ImportReport& r = result.report;
  std::printf("wrote %s\n", out.c_str());
  std::printf(
      "  frames           %zu at %.2f Hz (%zu hand samples, %zu outside the window, %zu outside the "
      "trajectory)\n",
      r.frames, result.trial.frame_rate, r.hand_samples, r.hand_samples_outside_window,
      r.hand_samples_outside_trajectory);
  std::printf("  tracked          left %.1f %%, right %.1f %% of frames (hand tracking v%d)\n",
              Percent(r.frames_tracked[0], r.frames), Percent(r.frames_tracked[1], r.frames),
              r.hand_tracking_version);
  if (!r.gaze_layout.empty())
    std::printf(
        "  gaze valid       %.1f %% of frames (%s, %zu samples, %zu outside the trajectory, %zu at %.2f m)\n",
        Percent(r.frames_gaze_valid, r.frames), r.gaze_layout.c_str(), r.gaze_samples,
        r.gaze_samples_outside_trajectory, r.gaze_samples_at_default_depth, options.default_gaze_depth_m);
  if (r.wrist_and_palm_version)
    std::printf("  wrist and palm   %zu samples (v%d)\n", r.wrist_and_palm_samples, r.wrist_and_palm_version);
  std::printf("  skipped rows     %zu\n", r.SkippedRows());
  constexpr size_t kShownPerFile = 5;
  for (const auto& file : r.files)
    for (size_t i = 0; i < file.skipped_rows.size() && i < kShownPerFile; ++i)
      std::printf("    %s\n", file.skipped_rows[i].c_str());
  for (const auto& note : r.notes) std::printf("  note: %s\n", note.c_str());
  return 0;
}

}  // namespace gazecast::cli
