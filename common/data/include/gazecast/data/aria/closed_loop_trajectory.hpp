// MPS closed_loop_trajectory.csv: the device pose T_world_device over time, and its interpolation.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gazecast/data/aria/csv_table.hpp"

namespace gazecast::aria {

struct DevicePoseSample {
  std::int64_t timestamp_us = 0;
  Eigen::Vector3d translation_world = Eigen::Vector3d::Zero();                // device origin in the world
  Eigen::Quaterniond rotation_world_device = Eigen::Quaterniond::Identity();  // unit
};

class ClosedLoopTrajectory {
 public:
  // Rows whose timestamp does not increase, or whose quaternion has (near) zero norm, count as bad rows.
  static ClosedLoopTrajectory Read(const std::string& path, BadRowPolicy policy, ReadReport* report);
  static ClosedLoopTrajectory Parse(const CsvTable& table, BadRowPolicy policy, ReadReport* report);
  explicit ClosedLoopTrajectory(std::vector<DevicePoseSample> samples);  // sorted, increasing times

  const std::vector<DevicePoseSample>& Samples() const { return samples_; }
  bool Empty() const { return samples_.empty(); }
  std::int64_t FirstTimeUs() const { return samples_.front().timestamp_us; }
  std::int64_t LastTimeUs() const { return samples_.back().timestamp_us; }
  bool Covers(double timestamp_us) const;

  // T_world_device at `timestamp_us`: translation interpolated linearly, rotation by slerp between the two
  // samples around it; exactly the sample at a sample time. nullopt outside [FirstTimeUs, LastTimeUs].
  std::optional<Eigen::Isometry3d> WorldFromDevice(double timestamp_us) const;

 private:
  std::vector<DevicePoseSample> samples_;
};

}  // namespace gazecast::aria
