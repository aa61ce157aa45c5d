#include "gazecast/data/aria/hand_tracking.hpp"

namespace gazecast::aria {

HandTrackingData ReadHandTracking(const std::string& path, BadRowPolicy policy) {
  return ParseHandTracking(CsvTable::Read(path), policy);
}

HandTrackingData ParseHandTracking(const CsvTable& table, BadRowPolicy policy) {
  HandTrackingData data;
  data.version = table.HasColumn("nx_left_palm_device") ? 2 : 1;
  const size_t timestamp = table.RequireColumn("tracking_timestamp_us");
  const char* side_names[2] = {"left", "right"};
  size_t confidence[2];
  size_t landmark[2][kAriaLandmarkCount][3];
  for (int side = 0; side < 2; ++side) {
    const std::string name = side_names[side];
    confidence[side] = table.RequireColumn(name + "_tracking_confidence");
    for (int k = 0; k < kAriaLandmarkCount; ++k)
      for (int axis = 0; axis < 3; ++axis)
        landmark[side][k][axis] = table.RequireColumn(std::string("t") + "xyz"[axis] + "_" + name +
                                                      "_landmark_" + std::to_string(k) + "_device");
  }
  ForEachRow(table, policy, &data.report, [&](const RowReader& row, int) {
    HandTrackingSample s;
    s.timestamp_us = row.Integer(timestamp);
    for (int side = 0; side < 2; ++side) {
      TrackedHand& hand = s.hands[side];
      hand.confidence = row.Number(confidence[side]);
      for (int k = 0; k < kAriaLandmarkCount; ++k)
        for (int axis = 0; axis < 3; ++axis)
          hand.landmarks_device[k][axis] = row.Number(landmark[side][k][axis]);
    }
    data.samples.push_back(s);
  });
  return data;
}

}  // namespace gazecast::aria
