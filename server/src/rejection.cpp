#include "rejection.hpp"

namespace gazecast::server {

const char* Name(Reason reason) {
  switch (reason) {
    case Reason::kEmptyDeviceId:
      return "empty_device_id";
    case Reason::kIdTooLong:
      return "id_too_long";
    case Reason::kUnknownDevice:
      return "unknown_device";
    case Reason::kTooManyDevices:
      return "too_many_devices";
    case Reason::kUnknownFrameId:
      return "unknown_frame_id";
    case Reason::kBadStamp:
      return "bad_stamp";
    case Reason::kTimeBackwards:
      return "time_backwards";
    case Reason::kNonFinite:
      return "non_finite";
    case Reason::kOutsideWorkspace:
      return "outside_workspace";
    case Reason::kBadConfidence:
      return "bad_confidence";
    case Reason::kBadKeypointCount:
      return "bad_keypoint_count";
    case Reason::kDuplicateObjectId:
      return "duplicate_object_id";
    case Reason::kCount:
      break;
  }
  return "unknown";
}

}  // namespace gazecast::server
