// MPS hand_tracking_results.csv (v1, and v2 which adds wrist and palm normals): per frame and hand a
// tracking confidence (-1 when the hand is not tracked) and 21 landmarks in Aria's order, device frame.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gazecast/data/aria/csv_table.hpp"
#include "gazecast/data/aria/hand_landmarks.hpp"

namespace gazecast::aria {

struct TrackedHand {
  double confidence = -1.0;
  AriaLandmarks landmarks_device;

  bool Tracked() const { return confidence > 0.0; }
};

struct HandTrackingSample {
  std::int64_t timestamp_us = 0;
  TrackedHand hands[2];  // indexed by gazecast::Side
};

struct HandTrackingData {
  int version = 1;  // 2 when the file has the palm and wrist normal columns
  std::vector<HandTrackingSample> samples;
  ReadReport report;
};

HandTrackingData ReadHandTracking(const std::string& path, BadRowPolicy policy);
HandTrackingData ParseHandTracking(const CsvTable& table, BadRowPolicy policy);

}  // namespace gazecast::aria
