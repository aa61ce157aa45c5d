// Assembles a gazecast::Trial from Project Aria MPS outputs plus an annotation (docs/aria-import.md).
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "gazecast/core/trial.hpp"
#include "gazecast/data/aria/annotation.hpp"
#include "gazecast/data/aria/closed_loop_trajectory.hpp"
#include "gazecast/data/aria/csv_table.hpp"
#include "gazecast/data/aria/eye_gaze.hpp"
#include "gazecast/data/aria/hand_tracking.hpp"
#include "gazecast/data/aria/wrist_and_palm_poses.hpp"

namespace gazecast::aria {

class ImportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Empty string = not given.
struct AriaInputPaths {
  std::string eye_gaze;
  std::string hand_tracking;  // required
  std::string wrist_and_palm;
  std::string trajectory;  // required unless ImportOptions::device_is_world
  std::string annotation;  // required
};

// The MPS files found in an MPS output folder (eye_gaze/, hand_tracking/, slam/ or trajectory/); the
// annotation is left empty. Throws ImportError if `mps_dir` is not a folder.
AriaInputPaths FindMpsFiles(const std::string& mps_dir);

struct ImportOptions {
  BadRowPolicy bad_rows = BadRowPolicy::kSkip;
  // A frame gets a gaze point interpolated between the gaze samples before and after it when they are at most
  // this far apart, else the nearer one if it is within half of this; otherwise gaze_valid is false.
  double max_gaze_gap_s = 0.2;
  // The same rule for hand samples when frames are resampled at the annotation's frame rate.
  double max_hand_gap_s = 0.2;
  double default_gaze_depth_m = 1.0;  // projectaria_tools' default for samples without a depth
  bool device_is_world = false;       // no trajectory: the world frame is the device frame
};

struct ImportReport {
  std::string gaze_layout;  // empty when no gaze file
  int hand_tracking_version = 0;
  int wrist_and_palm_version = 0;  // 0 when no wrist-and-palm file
  size_t hand_samples = 0;
  size_t hand_samples_outside_window = 0;
  size_t hand_samples_outside_trajectory = 0;  // dropped: no device pose for them
  size_t gaze_samples = 0;
  size_t gaze_samples_outside_trajectory = 0;
  size_t gaze_samples_at_default_depth = 0;
  size_t wrist_and_palm_samples = 0;
  size_t frames = 0;
  size_t frames_tracked[2] = {0, 0};  // by Side
  size_t frames_gaze_valid = 0;
  std::vector<ReadReport> files;
  std::vector<std::string> notes;

  size_t SkippedRows() const;
};

struct ImportResult {
  Trial trial;
  ImportReport report;
};

// Reads the files and assembles the trial. Throws CsvError, AnnotationError or ImportError.
ImportResult ImportAria(const AriaInputPaths& paths, const ImportOptions& options);

// The assembly step on parsed inputs; `trajectory` may be null only with options.device_is_world.
// `report` carries what the readers counted and is completed here.
ImportResult AssembleTrial(const Annotation& annotation, const HandTrackingData& hands,
                           const std::optional<EyeGazeData>& gaze, const ClosedLoopTrajectory* trajectory,
                           const ImportOptions& options, ImportReport report, const std::string& origin);

}  // namespace gazecast::aria
