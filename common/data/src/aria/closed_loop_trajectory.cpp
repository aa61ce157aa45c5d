#include "gazecast/data/aria/closed_loop_trajectory.hpp"

#include <algorithm>
#include <stdexcept>

namespace gazecast::aria {

ClosedLoopTrajectory::ClosedLoopTrajectory(std::vector<DevicePoseSample> samples)
    : samples_(std::move(samples)) {
  for (size_t i = 1; i < samples_.size(); ++i)
    if (samples_[i].timestamp_us <= samples_[i - 1].timestamp_us)
      throw std::invalid_argument("trajectory samples must have increasing timestamps");
}

ClosedLoopTrajectory ClosedLoopTrajectory::Read(const std::string& path, BadRowPolicy policy,
                                                ReadReport* report) {
  return Parse(CsvTable::Read(path), policy, report);
}

ClosedLoopTrajectory ClosedLoopTrajectory::Parse(const CsvTable& table, BadRowPolicy policy,
                                                 ReadReport* report) {
  const size_t timestamp = table.RequireColumn("tracking_timestamp_us");
  const char* translation_names[3] = {"tx_world_device", "ty_world_device", "tz_world_device"};
  const char* rotation_names[4] = {"qx_world_device", "qy_world_device", "qz_world_device",
                                   "qw_world_device"};
  size_t translation[3], rotation[4];
  for (int i = 0; i < 3; ++i) translation[i] = table.RequireColumn(translation_names[i]);
  for (int i = 0; i < 4; ++i) rotation[i] = table.RequireColumn(rotation_names[i]);
  std::vector<DevicePoseSample> samples;
  ForEachRow(table, policy, report, [&](const RowReader& row, int line) {
    DevicePoseSample s;
    s.timestamp_us = row.Integer(timestamp);
    if (!samples.empty() && s.timestamp_us <= samples.back().timestamp_us)
      throw CsvError(table.Path() + ":" + std::to_string(line) +
                     ": column tracking_timestamp_us: time does not increase (" +
                     std::to_string(s.timestamp_us) + " after " +
                     std::to_string(samples.back().timestamp_us) + ")");
    for (int i = 0; i < 3; ++i) s.translation_world[i] = row.Number(translation[i]);
    const Eigen::Quaterniond q(row.Number(rotation[3]), row.Number(rotation[0]), row.Number(rotation[1]),
                               row.Number(rotation[2]));
    if (q.norm() < 1e-6)
      throw CsvError(table.Path() + ":" + std::to_string(line) + ": column qw_world_device: zero quaternion");
    s.rotation_world_device = q.normalized();
    samples.push_back(s);
  });
  return ClosedLoopTrajectory(std::move(samples));
}

bool ClosedLoopTrajectory::Covers(double timestamp_us) const {
  return !samples_.empty() && timestamp_us >= static_cast<double>(FirstTimeUs()) &&
         timestamp_us <= static_cast<double>(LastTimeUs());
}

std::optional<Eigen::Isometry3d> ClosedLoopTrajectory::WorldFromDevice(double timestamp_us) const {
  if (!Covers(timestamp_us)) return std::nullopt;
  // First sample later than the query; the query lies in [before, after).
  auto after = std::upper_bound(samples_.begin(), samples_.end(), timestamp_us,
                                [](double t, const DevicePoseSample& s) { return t < s.timestamp_us; });
  const DevicePoseSample& before = *(after - 1);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (after == samples_.end() || timestamp_us == static_cast<double>(before.timestamp_us)) {
    pose.linear() = before.rotation_world_device.toRotationMatrix();
    pose.translation() = before.translation_world;
    return pose;
  }
  const double alpha = (timestamp_us - static_cast<double>(before.timestamp_us)) /
                       static_cast<double>(after->timestamp_us - before.timestamp_us);
  // Eigen's slerp takes the shorter arc, so q and -q samples interpolate correctly.
  pose.linear() = before.rotation_world_device.slerp(alpha, after->rotation_world_device).toRotationMatrix();
  pose.translation() = (1.0 - alpha) * before.translation_world + alpha * after->translation_world;
  return pose;
}

}  // namespace gazecast::aria
