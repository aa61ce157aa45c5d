#include "gazecast/data/aria/wrist_and_palm_poses.hpp"

#include <array>

namespace gazecast::aria {
namespace {

// Columns `<prefix>x_<side>_<part>_device` .. z.
std::array<size_t, 3> VectorColumns(const CsvTable& table, const std::string& prefix, const std::string& side,
                                    const std::string& part) {
  std::array<size_t, 3> columns;
  for (int axis = 0; axis < 3; ++axis)
    columns[axis] = table.RequireColumn(prefix + "xyz"[axis] + "_" + side + "_" + part + "_device");
  return columns;
}

Eigen::Vector3d ReadVector(const RowReader& row, const std::array<size_t, 3>& columns) {
  return {row.Number(columns[0]), row.Number(columns[1]), row.Number(columns[2])};
}

}  // namespace

WristAndPalmData ReadWristAndPalmPoses(const std::string& path, BadRowPolicy policy) {
  return ParseWristAndPalmPoses(CsvTable::Read(path), policy);
}

WristAndPalmData ParseWristAndPalmPoses(const CsvTable& table, BadRowPolicy policy) {
  WristAndPalmData data;
  data.version = table.HasColumn("nx_left_palm_device") ? 2 : 1;
  const size_t timestamp = table.RequireColumn("tracking_timestamp_us");
  struct SideColumns {
    size_t confidence;
    std::array<size_t, 3> wrist, palm, palm_normal, wrist_normal;
  } sides[2];
  const char* side_names[2] = {"left", "right"};
  for (int side = 0; side < 2; ++side) {
    const std::string name = side_names[side];
    sides[side].confidence = table.RequireColumn(name + "_tracking_confidence");
    sides[side].wrist = VectorColumns(table, "t", name, "wrist");
    sides[side].palm = VectorColumns(table, "t", name, "palm");
    if (data.version == 2) {
      sides[side].palm_normal = VectorColumns(table, "n", name, "palm");
      sides[side].wrist_normal = VectorColumns(table, "n", name, "wrist");
    }
  }
  ForEachRow(table, policy, &data.report, [&](const RowReader& row, int) {
    WristAndPalmSample s;
    s.timestamp_us = row.Integer(timestamp);
    for (int side = 0; side < 2; ++side) {
      WristAndPalm& hand = s.hands[side];
      hand.confidence = row.Number(sides[side].confidence);
      hand.wrist_device = ReadVector(row, sides[side].wrist);
      hand.palm_device = ReadVector(row, sides[side].palm);
      if (data.version == 2)
        hand.normals = WristAndPalm::Normals{ReadVector(row, sides[side].palm_normal),
                                             ReadVector(row, sides[side].wrist_normal)};
    }
    data.samples.push_back(s);
  });
  return data;
}

}  // namespace gazecast::aria
