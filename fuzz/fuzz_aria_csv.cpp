// Aria MPS CSV text (docs/aria-import.md) through every reader, skipping and failing on bad rows: data, or
// std::exception naming the file and line; never a crash.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "gazecast/data/aria/closed_loop_trajectory.hpp"
#include "gazecast/data/aria/csv_table.hpp"
#include "gazecast/data/aria/eye_gaze.hpp"
#include "gazecast/data/aria/hand_tracking.hpp"
#include "gazecast/data/aria/wrist_and_palm_poses.hpp"

namespace aria = gazecast::aria;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const auto table =
        aria::CsvTable::FromText(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
    for (const auto policy : {aria::BadRowPolicy::kSkip, aria::BadRowPolicy::kFail}) {
      try {
        aria::ParseEyeGaze(table, policy);
      } catch (const std::exception&) {
      }
      try {
        aria::ParseHandTracking(table, policy);
      } catch (const std::exception&) {
      }
      try {
        aria::ParseWristAndPalmPoses(table, policy);
      } catch (const std::exception&) {
      }
      try {
        aria::ReadReport report;
        aria::ClosedLoopTrajectory::Parse(table, policy, &report);
      } catch (const std::exception&) {
      }
    }
  } catch (const std::exception&) {
  }
  return 0;
}
