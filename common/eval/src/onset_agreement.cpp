#include "gazecast/eval/onset_agreement.hpp"

#include <stdexcept>
#include <string>

#include "gazecast/core/kinematics.hpp"

namespace gazecast::eval {

OnsetAgreement MeasureOnsets(const std::vector<Trial>& trials, const std::vector<Trial>& references,
                             const OnsetConfig& config, const OnsetTolerance& tolerance) {
  if (trials.size() != references.size())
    throw std::invalid_argument("onsets: " + std::to_string(trials.size()) + " trials but " +
                                std::to_string(references.size()) + " references");
  OnsetAgreement a;
  double offset_sum = 0;
  for (size_t i = 0; i < trials.size(); ++i) {
    const Trial& t = trials[i];
    const Trial& reference = references[i];
    if (t.frames.size() != reference.frames.size() || t.frame_rate != reference.frame_rate)
      throw std::invalid_argument(
          "onsets: " + t.subject + " " + t.motion + " has " + std::to_string(t.frames.size()) +
          " frames at " + std::to_string(t.frame_rate) + " Hz, its reference " +
          std::to_string(reference.frames.size()) + " at " + std::to_string(reference.frame_rate) + " Hz");
    ++a.trials;
    const int detected = DetectedOnset(t, config);
    if (detected < 0) {
      ++a.not_found;
      continue;
    }
    const int offset = detected - OfflineOnset(reference);
    offset_sum += offset;
    if (offset < -FramesAtRate(tolerance.early, 30, t.frame_rate))
      ++a.early;
    else if (offset > FramesAtRate(tolerance.late, 30, t.frame_rate))
      ++a.late;
    else
      ++a.on_time;
  }
  const int found = a.trials - a.not_found;
  if (found > 0) a.mean_offset_frames = offset_sum / found;
  return a;
}

nlohmann::json ToJson(const OnsetAgreement& a) {
  return {{"trials", a.trials}, {"early", a.early},         {"on_time", a.on_time},
          {"late", a.late},     {"not_found", a.not_found}, {"mean_offset_frames", a.mean_offset_frames}};
}

}  // namespace gazecast::eval
