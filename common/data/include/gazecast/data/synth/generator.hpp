// Synthetic egocentric grasp trials following the paper's protocol: 15 subjects, the 7 motions of its
// Table I, each object grasped 5 times from random table positions plus one writing trial (31 a subject).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gazecast/core/trial.hpp"
#include "gazecast/data/synth/subject.hpp"

namespace gazecast::synth {

struct SynthOptions {
  uint64_t seed = 1;
  int subjects = 15;
  int grasps_per_object = 5;
  double frame_rate = 30.0;
  std::string styles = "mixed";  // "reference", "varied", or "mixed": odd subjects (S01, S03, ...) reference
};

// The style of subject `index` under `options.styles`; throws std::invalid_argument on an unknown name.
Style StyleOf(int subject_index, const SynthOptions& options);

// One trial; deterministic for (options.seed, subject, motion, repetition).
Trial GenerateTrial(const Subject& subject, int subject_index, const std::string& motion, int repetition,
                    const SynthOptions& options);

// The whole protocol for one subject, in protocol order. Each trial's source is "synthetic/<style>".
std::vector<Trial> GenerateSubject(int subject_index, const SynthOptions& options);

}  // namespace gazecast::synth
