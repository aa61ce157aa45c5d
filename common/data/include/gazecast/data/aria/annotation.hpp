// The per-trial annotation that the MPS outputs lack (docs/aria-import.md): who, what motion, the scene
// objects in the trajectory's world frame, the target(s), when contact happens, and optionally the device's
// T_device_cpf and a time window that cuts the trial out of a longer recording.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "gazecast/core/trial.hpp"

namespace gazecast::aria {

class AnnotationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Annotation {
  std::string subject;
  std::string motion;  // one of gazecast::kMotions
  HandsUsed hands = HandsUsed::kRight;
  std::optional<double> frame_rate;  // resample at this rate; otherwise frames are the hand tracking samples
  std::optional<std::int64_t> window_start_us, window_end_us;  // device time, inclusive
  std::vector<SceneObject> objects;                            // world frame
  std::vector<int> target_ids;
  std::optional<std::int64_t> contact_time_us;  // device time; exactly one of these two is set
  std::optional<int> contact_frame;
  std::optional<Eigen::Isometry3d> device_from_cpf;
};

// Throws AnnotationError `origin: field: problem`.
Annotation ParseAnnotation(const std::string& json_text, const std::string& origin);
Annotation ReadAnnotation(const std::string& path);

}  // namespace gazecast::aria
