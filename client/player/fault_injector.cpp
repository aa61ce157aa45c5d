#include "fault_injector.hpp"

#include <cmath>

namespace gazecast::player {

void FaultInjector::Restamp(std_msgs::msg::Header* header, const std::string& device) {
  double t = dds::FromStamp(header->stamp()) + clock_offset_[device];
  if (options_.jitter_s > 0) {
    t += rng_.Normal(0.0, options_.jitter_s);
    ++counts_.jittered;
  }
  header->stamp(dds::ToStamp(t));
  if (rng_.Chance(options_.bad_frame_id)) {
    header->frame_id("camera_optical");
    ++counts_.bad_frame_ids;
  }
}

bool FaultInjector::Apply(Message* message) {
  if (!options_.Any()) return true;
  if (auto* hands = std::get_if<gazecast_msgs::msg::Hands>(message)) {
    if (rng_.Chance(options_.drop)) return ++counts_.dropped, false;
    const std::string& device = hands->device_id();
    if (options_.clock_jump_every > 0 && ++hands_frames_[device] % options_.clock_jump_every == 0) {
      clock_offset_[device] += 30.0;
      ++counts_.clock_jumps;
    }
    if (rng_.Chance(options_.nan)) {
      // A NaN in a tracked hand, where the server must look at it.
      if (hands->right_tracked()) {
        hands->right()[rng_.Int(0, 62)] = NAN;
      } else {
        hands->left()[rng_.Int(0, 62)] = NAN;
        hands->left_tracked(true);
      }
      ++counts_.nans;
    }
    Restamp(&hands->header(), device);
  } else if (auto* gaze = std::get_if<gazecast_msgs::msg::Gaze>(message)) {
    if (rng_.Chance(options_.drop)) return ++counts_.dropped, false;
    Restamp(&gaze->header(), gaze->device_id());
  }
  return true;
}

}  // namespace gazecast::player
