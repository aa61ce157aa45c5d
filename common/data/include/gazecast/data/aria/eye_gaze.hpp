// MPS eye gaze CSVs, all three column layouts, and the 3D gaze point in the Central Pupil Frame (CPF:
// x to the wearer's left, y up, z forward, origin between the eyes) the way projectaria_tools derives it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gazecast/data/aria/csv_table.hpp"

namespace gazecast::aria {

enum class EyeGazeLayout {
  kGen1Combined,  // pre-2024 model (generalized_eye_gaze.csv): yaw, pitch, depth_m often empty
  kGen1Vergence,  // 2024 vergence model (generalized_gaze.csv): left/right yaw, shared pitch, depth_m
  kGen2,          // Gen2 (general_/personalized_eye_gaze.csv): per-eye yaw and pitch, eye origins, no depth
};
const char* ToString(EyeGazeLayout layout);

// Throws CsvError naming the file when the header matches none of the layouts.
EyeGazeLayout DetectEyeGazeLayout(const CsvTable& table);

struct EyeOrigins {
  Eigen::Vector3d left_cpf = Eigen::Vector3d::Zero();
  Eigen::Vector3d right_cpf = Eigen::Vector3d::Zero();
};

struct EyeGazeSample {
  std::int64_t timestamp_us = 0;
  double yaw_rad = 0.0;  // combined (cyclopean) gaze direction
  double pitch_rad = 0.0;
  std::optional<double> depth_m;  // distance from the CPF origin to the fixation; nullopt if unknown
  // Gen1 vergence and Gen2 only.
  double left_yaw_rad = 0.0, right_yaw_rad = 0.0;
  double left_pitch_rad = 0.0, right_pitch_rad = 0.0;  // Gen1 vergence: both equal the shared pitch
  std::optional<EyeOrigins> eyes;
};

struct EyeGazeData {
  EyeGazeLayout layout = EyeGazeLayout::kGen1Combined;
  std::vector<EyeGazeSample> samples;  // in file order
  ReadReport report;
};

EyeGazeData ReadEyeGaze(const std::string& path, BadRowPolicy policy);
EyeGazeData ParseEyeGaze(const CsvTable& table, BadRowPolicy policy);

// Unit direction of (tan yaw, tan pitch, 1) in CPF: yaw is the angle of the ray projected on the x-z plane,
// pitch on the y-z plane, both measured from z.
Eigen::Vector3d GazeDirectionCpf(double yaw_rad, double pitch_rad);
// The gaze point at `depth_m` along GazeDirectionCpf (projectaria_tools' getEyeGazePointAtDepth).
Eigen::Vector3d GazePointAtDepthCpf(double yaw_rad, double pitch_rad, double depth_m);

// Gen1 vergence: the combined yaw of two eye rays starting at x = ±IPD/2 that share one pitch.
// projectaria_tools intersects the rays in the x-z plane and takes atan(x/z) of the intersection; that ratio
// is the mean of the two tangents for any IPD, which is how it is computed here (no division by tan(right) -
// tan(left)).
double CombinedYawFromEyes(double left_yaw_rad, double right_yaw_rad);

// Gen2: the vergence point of the two eye rays, each ray from its eye origin in direction
// (sin yaw cos pitch, sin pitch, cos yaw cos pitch), as in projectaria_tools' Gen2 reader. `converges` is
// false (and `point_cpf` meaningless) when the rays verge by less than 0.75 degrees, meet behind an eye, miss
// each other by more than 3 cm, or meet farther than 6 m ahead.
struct Vergence {
  Eigen::Vector3d point_cpf = Eigen::Vector3d::Zero();
  bool converges = false;
};
Vergence TriangulateEyeRays(const EyeOrigins& eyes, double left_yaw_rad, double left_pitch_rad,
                            double right_yaw_rad, double right_pitch_rad);

// The 3D gaze point of a sample in CPF. Gen1 layouts: combined yaw and pitch at depth_m. Gen2: the vergence
// point. When the depth is unknown (empty or non-positive depth_m, Gen2 rays that do not converge) the point
// is placed at `fallback_depth_m` along the combined direction and `*used_fallback` is set.
Eigen::Vector3d GazePointCpf(const EyeGazeSample& sample, EyeGazeLayout layout, double fallback_depth_m,
                             bool* used_fallback);

}  // namespace gazecast::aria
