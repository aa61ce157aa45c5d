// Why the server refused a sample: one enum whose stable names the Status message, the log and the log's
// rate limit all use, plus the detail that only the log line carries.
#pragma once

#include <array>
#include <optional>
#include <string>

namespace gazecast::server {

enum class Reason {
  kEmptyDeviceId,
  kIdTooLong,
  kUnknownDevice,
  kTooManyDevices,
  kUnknownFrameId,
  kBadStamp,
  kTimeBackwards,
  kNonFinite,
  kOutsideWorkspace,
  kBadConfidence,
  kBadKeypointCount,
  kDuplicateObjectId,
  kCount  // not a reason: the number of them
};
constexpr int kReasonCount = static_cast<int>(Reason::kCount);

// "empty_device_id", "unknown_device", ...: stable, for counters and dashboards.
const char* Name(Reason reason);

struct Rejection {
  Reason reason;
  std::string detail;  // for the log: which field, which value
};
using CheckResult = std::optional<Rejection>;

// Counts per reason.
using ReasonCounts = std::array<unsigned long long, kReasonCount>;

}  // namespace gazecast::server
