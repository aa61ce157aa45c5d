#include "gazecast/data/aria/eye_gaze.hpp"

#include <algorithm>
#include <cmath>

namespace gazecast::aria {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMinVergenceAngleRad = 0.75 * kPi / 180.0;
constexpr double kMaxRayMissDistanceM = 0.03;
constexpr double kMaxVergenceDepthM = 6.0;

Eigen::Vector3d SphericalDirection(double yaw_rad, double pitch_rad) {
  const double cos_pitch = std::cos(pitch_rad);
  return {std::sin(yaw_rad) * cos_pitch, std::sin(pitch_rad), std::cos(yaw_rad) * cos_pitch};
}

struct Columns {
  size_t timestamp = 0, yaw = 0, pitch = 0, depth = 0;
  size_t left_yaw = 0, right_yaw = 0, left_pitch = 0, right_pitch = 0;
  size_t eye[6] = {0, 0, 0, 0, 0, 0};  // tx, ty, tz of the left eye, then of the right eye
};

Columns FindColumns(const CsvTable& table, EyeGazeLayout layout) {
  Columns c;
  c.timestamp = table.RequireColumn("tracking_timestamp_us");
  c.pitch = table.RequireColumn("pitch_rads_cpf");
  if (layout == EyeGazeLayout::kGen1Combined || layout == EyeGazeLayout::kGen2)
    c.yaw = table.RequireColumn("yaw_rads_cpf");
  if (layout != EyeGazeLayout::kGen2) c.depth = table.RequireColumn("depth_m");
  if (layout != EyeGazeLayout::kGen1Combined) {
    c.left_yaw = table.RequireColumn("left_yaw_rads_cpf");
    c.right_yaw = table.RequireColumn("right_yaw_rads_cpf");
    const char* eye_columns[6] = {"tx_left_eye_cpf",  "ty_left_eye_cpf",  "tz_left_eye_cpf",
                                  "tx_right_eye_cpf", "ty_right_eye_cpf", "tz_right_eye_cpf"};
    for (int i = 0; i < 6; ++i) c.eye[i] = table.RequireColumn(eye_columns[i]);
  }
  if (layout == EyeGazeLayout::kGen2) {
    c.left_pitch = table.RequireColumn("left_pitch_rads_cpf");
    c.right_pitch = table.RequireColumn("right_pitch_rads_cpf");
  }
  return c;
}

}  // namespace

const char* ToString(EyeGazeLayout layout) {
  switch (layout) {
    case EyeGazeLayout::kGen1Combined:
      return "gen1-combined";
    case EyeGazeLayout::kGen1Vergence:
      return "gen1-vergence";
    case EyeGazeLayout::kGen2:
      return "gen2";
  }
  return "?";
}

EyeGazeLayout DetectEyeGazeLayout(const CsvTable& table) {
  const bool per_eye_yaw = table.HasColumn("left_yaw_rads_cpf") && table.HasColumn("right_yaw_rads_cpf");
  const bool per_eye_pitch =
      table.HasColumn("left_pitch_rads_cpf") && table.HasColumn("right_pitch_rads_cpf");
  if (per_eye_yaw && per_eye_pitch) return EyeGazeLayout::kGen2;
  if (per_eye_yaw && table.HasColumn("depth_m")) return EyeGazeLayout::kGen1Vergence;
  if (table.HasColumn("yaw_rads_cpf") && table.HasColumn("pitch_rads_cpf"))
    return EyeGazeLayout::kGen1Combined;
  throw CsvError(
      table.Path() +
      ":1: not an MPS eye gaze file (expected yaw_rads_cpf or left_yaw_rads_cpf/right_yaw_rads_cpf)");
}

EyeGazeData ReadEyeGaze(const std::string& path, BadRowPolicy policy) {
  return ParseEyeGaze(CsvTable::Read(path), policy);
}

EyeGazeData ParseEyeGaze(const CsvTable& table, BadRowPolicy policy) {
  EyeGazeData data;
  data.layout = DetectEyeGazeLayout(table);
  const Columns c = FindColumns(table, data.layout);
  const EyeGazeLayout layout = data.layout;
  ForEachRow(table, policy, &data.report, [&](const RowReader& row, int) {
    EyeGazeSample s;
    s.timestamp_us = row.Integer(c.timestamp);
    s.pitch_rad = row.Number(c.pitch);
    if (layout != EyeGazeLayout::kGen2) {
      const auto depth = row.OptionalNumber(c.depth);
      if (depth && *depth > 0.0) s.depth_m = depth;
    }
    if (layout == EyeGazeLayout::kGen1Combined) {
      s.yaw_rad = row.Number(c.yaw);
    } else {
      s.left_yaw_rad = row.Number(c.left_yaw);
      s.right_yaw_rad = row.Number(c.right_yaw);
      EyeOrigins eyes;
      for (int k = 0; k < 3; ++k) {
        eyes.left_cpf[k] = row.Number(c.eye[k]);
        eyes.right_cpf[k] = row.Number(c.eye[3 + k]);
      }
      s.eyes = eyes;
      if (layout == EyeGazeLayout::kGen1Vergence) {
        s.yaw_rad = CombinedYawFromEyes(s.left_yaw_rad, s.right_yaw_rad);
        s.left_pitch_rad = s.right_pitch_rad = s.pitch_rad;
      } else {
        s.yaw_rad = row.Number(c.yaw);
        s.left_pitch_rad = row.Number(c.left_pitch);
        s.right_pitch_rad = row.Number(c.right_pitch);
      }
    }
    data.samples.push_back(s);
  });
  return data;
}

Eigen::Vector3d GazeDirectionCpf(double yaw_rad, double pitch_rad) {
  return Eigen::Vector3d(std::tan(yaw_rad), std::tan(pitch_rad), 1.0).normalized();
}

Eigen::Vector3d GazePointAtDepthCpf(double yaw_rad, double pitch_rad, double depth_m) {
  return GazeDirectionCpf(yaw_rad, pitch_rad) * depth_m;
}

double CombinedYawFromEyes(double left_yaw_rad, double right_yaw_rad) {
  return std::atan(0.5 * (std::tan(left_yaw_rad) + std::tan(right_yaw_rad)));
}

Vergence TriangulateEyeRays(const EyeOrigins& eyes, double left_yaw_rad, double left_pitch_rad,
                            double right_yaw_rad, double right_pitch_rad) {
  const Eigen::Vector3d left_dir = SphericalDirection(left_yaw_rad, left_pitch_rad);
  const Eigen::Vector3d right_dir = SphericalDirection(right_yaw_rad, right_pitch_rad);
  const double cos_angle = std::clamp(left_dir.dot(right_dir), -1.0, 1.0);
  const double sin2_angle = 1.0 - cos_angle * cos_angle;
  Vergence v;
  if (cos_angle > std::cos(kMinVergenceAngleRad) || sin2_angle < 1e-12) return v;
  // Closest points left_origin + a*left_dir and right_origin + b*right_dir of the two lines.
  const Eigen::Vector3d between = eyes.left_cpf - eyes.right_cpf;
  const double left_along = left_dir.dot(between);
  const double right_along = right_dir.dot(between);
  const double a = (cos_angle * right_along - left_along) / sin2_angle;
  const double b = (right_along - cos_angle * left_along) / sin2_angle;
  if (a < 0.0 || b < 0.0) return v;
  const Eigen::Vector3d on_left = eyes.left_cpf + a * left_dir;
  const Eigen::Vector3d on_right = eyes.right_cpf + b * right_dir;
  if ((on_left - on_right).norm() > kMaxRayMissDistanceM) return v;
  v.point_cpf = 0.5 * (on_left + on_right);
  const Eigen::Vector3d cyclopean_origin = 0.5 * (eyes.left_cpf + eyes.right_cpf);
  const Eigen::Vector3d mean_dir = (left_dir + right_dir).normalized();
  v.converges = mean_dir.dot(v.point_cpf - cyclopean_origin) <= kMaxVergenceDepthM;
  return v;
}

Eigen::Vector3d GazePointCpf(const EyeGazeSample& sample, EyeGazeLayout layout, double fallback_depth_m,
                             bool* used_fallback) {
  *used_fallback = false;
  if (layout == EyeGazeLayout::kGen2 && sample.eyes) {
    const Vergence v = TriangulateEyeRays(*sample.eyes, sample.left_yaw_rad, sample.left_pitch_rad,
                                          sample.right_yaw_rad, sample.right_pitch_rad);
    if (v.converges) return v.point_cpf;
  } else if (sample.depth_m) {
    return GazePointAtDepthCpf(sample.yaw_rad, sample.pitch_rad, *sample.depth_m);
  }
  *used_fallback = true;
  return GazePointAtDepthCpf(sample.yaw_rad, sample.pitch_rad, fallback_depth_m);
}

}  // namespace gazecast::aria
