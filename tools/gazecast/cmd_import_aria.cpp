// gazecast import-aria: Project Aria MPS outputs + an annotation -> one trial file.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "gazecast/core/trial_io.hpp"
#include "gazecast/data/aria/importer.hpp"

namespace gazecast::tool {
namespace {

struct ImportArgs {
  std::string mps, out;
  aria::AriaInputPaths paths;
  aria::ImportOptions options;
  bool strict = false;
};

double Percent(size_t part, size_t whole) {
  return whole ? 100.0 * part / whole : 0.0;
}

int ImportAria(const ImportArgs& a) {
  aria::AriaInputPaths paths = a.paths;
  if (!a.mps.empty()) {  // the files found there, unless named one by one
    const aria::AriaInputPaths found = aria::FindMpsFiles(a.mps);
    for (auto [given, in_mps] : {std::pair{&paths.eye_gaze, &found.eye_gaze},
                                 {&paths.hand_tracking, &found.hand_tracking},
                                 {&paths.wrist_and_palm, &found.wrist_and_palm},
                                 {&paths.trajectory, &found.trajectory}})
      if (given->empty()) *given = *in_mps;
  }
  aria::ImportOptions options = a.options;
  options.bad_rows = a.strict ? aria::BadRowPolicy::kFail : aria::BadRowPolicy::kSkip;
  if (options.device_is_world && a.paths.trajectory.empty()) paths.trajectory.clear();
  const std::string& out = a.out;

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

}  // namespace

Command AddImportAria(CLI::App& tool) {
  auto a = std::make_shared<ImportArgs>();
  CLI::App* app = tool.add_subcommand("import-aria",
                                      "Converts Project Aria MPS outputs into a gazecast trial "
                                      "(docs/aria-import.md).");
  auto file = [&](const char* name, std::string* path, const char* help) {
    return app->add_option(name, *path, help)->check(CLI::ExistingFile);
  };
  app->add_option("--mps", a->mps,
                  "MPS output folder: eye_gaze/, hand_tracking/, slam/ (or trajectory/) are searched; "
                  "--gaze/--hands/--wrist-palm/--trajectory override what is found there")
      ->check(CLI::ExistingDirectory);
  file("--gaze", &a->paths.eye_gaze, "eye gaze CSV (any of the three MPS layouts)");
  file("--hands", &a->paths.hand_tracking, "hand_tracking_results.csv (v1 or v2), required");
  file("--wrist-palm", &a->paths.wrist_and_palm, "wrist_and_palm_poses.csv (v1 or v2), read and checked");
  file("--trajectory", &a->paths.trajectory, "closed_loop_trajectory.csv, required unless --device-is-world");
  file("--annotation", &a->paths.annotation,
       "the trial annotation JSON (subject, motion, objects, targets, "
       "contact)")
      ->required();
  app->add_option("--out", a->out, "the trial file to write (*.trial.json)")->required();
  app->add_flag("--strict", a->strict, "stop at the first malformed row instead of skipping it");
  app->add_flag("--device-is-world", a->options.device_is_world,
                "no trajectory: keep everything in the device frame");
  app->add_option("--max-gaze-gap", a->options.max_gaze_gap_s,
                  "largest gaze sample gap bridged by interpolation (s)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_option("--max-hand-gap", a->options.max_hand_gap_s,
                  "the same for hand samples when resampling (s)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_option("--gaze-depth", a->options.default_gaze_depth_m, "depth for gaze samples without one (m)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  return {app, [a](const std::string&) { return ImportAria(*a); }};
}

}  // namespace gazecast::tool
