#include "sample_checks.hpp"

#include <algorithm>
#include <cmath>

#include "gazecast/core/printable.hpp"

namespace gazecast::server {
namespace {

CheckResult CheckLength(const std::string& text, const std::string& field) {
  if (text.size() <= kMaxIdBytes) return std::nullopt;
  return Rejection{Reason::kIdTooLong, field + " of " + std::to_string(text.size()) + " bytes (at most " +
                                           std::to_string(kMaxIdBytes) + ")"};
}

CheckResult CheckHeader(const std_msgs::msg::Header& header, const std::string& device,
                        const ServerConfig& config) {
  if (device.empty()) return Rejection{Reason::kEmptyDeviceId, "empty device_id"};
  if (auto r = CheckLength(device, "device_id")) return r;
  if (auto r = CheckLength(header.frame_id(), "frame_id")) return r;
  if (!config.devices.empty() &&
      std::find(config.devices.begin(), config.devices.end(), device) == config.devices.end())
    return Rejection{Reason::kUnknownDevice, "unknown device '" + Printable(device) + "'"};
  if (header.frame_id() != config.frame_id)
    return Rejection{Reason::kUnknownFrameId, "unknown frame_id '" + Printable(header.frame_id()) +
                                                  "' (expected '" + config.frame_id + "')"};
  if (header.stamp().nanosec() > 999999999u)
    return Rejection{Reason::kBadStamp, "stamp nanosec out of range"};
  return std::nullopt;
}

template <size_t N>
CheckResult CheckPoints(const std::array<double, N>& values, size_t count, const char* field, double limit) {
  for (size_t i = 0; i < count; ++i) {
    if (!std::isfinite(values[i]))
      return Rejection{Reason::kNonFinite,
                       std::string("non-finite ") + field + "[" + std::to_string(i) + "]"};
    if (std::abs(values[i]) > limit)
      return Rejection{Reason::kOutsideWorkspace, std::string(field) + "[" + std::to_string(i) +
                                                      "] = " + std::to_string(values[i]) +
                                                      " m is outside the workspace"};
  }
  return std::nullopt;
}

bool InUnitRange(float x) {
  return std::isfinite(x) && x >= 0.0f && x <= 1.0f;
}

}  // namespace

CheckResult CheckHands(const gazecast_msgs::msg::Hands& m, const ServerConfig& config) {
  if (auto r = CheckHeader(m.header(), m.device_id(), config)) return r;
  if (m.left_tracked())
    if (auto r = CheckPoints(m.left(), m.left().size(), "left", config.workspace_limit_m)) return r;
  if (m.right_tracked())
    if (auto r = CheckPoints(m.right(), m.right().size(), "right", config.workspace_limit_m)) return r;
  if (!InUnitRange(m.left_confidence()) || !InUnitRange(m.right_confidence()))
    return Rejection{Reason::kBadConfidence, "confidence outside [0, 1]"};
  return std::nullopt;
}

CheckResult CheckGaze(const gazecast_msgs::msg::Gaze& m, const ServerConfig& config) {
  if (auto r = CheckHeader(m.header(), m.device_id(), config)) return r;
  if (m.valid())
    if (auto r = CheckPoints(m.fixation(), 3, "fixation", config.workspace_limit_m)) return r;
  if (!InUnitRange(m.confidence())) return Rejection{Reason::kBadConfidence, "confidence outside [0, 1]"};
  return std::nullopt;
}

CheckResult CheckObjects(const gazecast_msgs::msg::Objects& m, const ServerConfig& config) {
  if (auto r = CheckHeader(m.header(), m.device_id(), config)) return r;
  for (const auto& o : m.objects()) {
    const std::string name = "object " + std::to_string(o.id());
    if (auto r = CheckLength(o.label(), name + " label")) return r;
    if (o.keypoint_count() < 1 || o.keypoint_count() > 4)
      return Rejection{Reason::kBadKeypointCount,
                       name + ": keypoint_count " + std::to_string(o.keypoint_count()) + " outside 1..4"};
    if (auto r = CheckPoints(o.keypoints(), 3u * o.keypoint_count(), "keypoints", config.workspace_limit_m))
      return Rejection{r->reason, name + ": " + r->detail};
  }
  for (size_t i = 0; i < m.objects().size(); ++i)
    for (size_t j = i + 1; j < m.objects().size(); ++j)
      if (m.objects()[i].id() == m.objects()[j].id())
        return Rejection{Reason::kDuplicateObjectId,
                         "duplicate object id " + std::to_string(m.objects()[i].id())};
  return std::nullopt;
}

}  // namespace gazecast::server
