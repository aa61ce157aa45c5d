// MPS wrist_and_palm_poses.csv (v1, and v2 which adds palm and wrist normals): per frame and hand a tracking
// confidence (-1 when the hand is not tracked) and the wrist and palm positions in the device frame.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gazecast/data/aria/csv_table.hpp"

namespace gazecast::aria {

struct WristAndPalm {
  double confidence = -1.0;
  Eigen::Vector3d wrist_device = Eigen::Vector3d::Zero();
  Eigen::Vector3d palm_device = Eigen::Vector3d::Zero();
  struct Normals {
    Eigen::Vector3d palm_device = Eigen::Vector3d::Zero();
    Eigen::Vector3d wrist_device = Eigen::Vector3d::Zero();
  };
  std::optional<Normals> normals;  // v2 only

  bool Tracked() const { return confidence > 0.0; }
};

struct WristAndPalmSample {
  std::int64_t timestamp_us = 0;
  WristAndPalm hands[2];  // indexed by gazecast::Side
};

struct WristAndPalmData {
  int version = 1;
  std::vector<WristAndPalmSample> samples;
  ReadReport report;
};

WristAndPalmData ReadWristAndPalmPoses(const std::string& path, BadRowPolicy policy);
WristAndPalmData ParseWristAndPalmPoses(const CsvTable& table, BadRowPolicy policy);

}  // namespace gazecast::aria
