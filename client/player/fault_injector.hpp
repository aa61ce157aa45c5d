// Deliberate sensor faults for tests: dropped frames, NaN joints, stamp jitter, clock jumps, wrong frame ids.
#pragma once

#include <map>
#include <string>

#include "gazecast/core/rng.hpp"
#include "schedule.hpp"

namespace gazecast::player {

struct FaultOptions {
  double drop = 0.0;          // chance a hands or gaze sample is not sent
  double nan = 0.0;           // chance a hands sample carries a NaN joint
  double jitter_s = 0.0;      // standard deviation of noise added to stamps
  int clock_jump_every = 0;   // every this many hands frames a device's clock jumps 30 s forward (0: never)
  double bad_frame_id = 0.0;  // chance a sample names an unknown frame id
  uint64_t seed = 1;

  bool Any() const { return drop > 0 || nan > 0 || jitter_s > 0 || clock_jump_every > 0 || bad_frame_id > 0; }
};

struct FaultCounts {
  uint64_t dropped = 0, nans = 0, jittered = 0, clock_jumps = 0, bad_frame_ids = 0;
};

class FaultInjector {
 public:
  explicit FaultInjector(const FaultOptions& options) : options_(options), rng_(options.seed) {}

  // Alters `message` in place; returns false if it is to be dropped.
  bool Apply(Message* message);
  const FaultCounts& Counts() const { return counts_; }

 private:
  void Restamp(std_msgs::msg::Header* header, const std::string& device);

  FaultOptions options_;
  Rng rng_;
  FaultCounts counts_;
  std::map<std::string, double> clock_offset_;
  std::map<std::string, int> hands_frames_;
};

}  // namespace gazecast::player
