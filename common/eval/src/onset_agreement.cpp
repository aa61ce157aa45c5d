#include "gazecast/eval/onset_agreement.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "gazecast/core/kinematics.hpp"

namespace gazecast::eval {

std::string ReferenceMismatch(const Trial& trial, const Trial& reference) {
  char buf[160];
  if (trial.subject != reference.subject || trial.motion != reference.motion)
    return "it is " + reference.subject + " " + reference.motion + ", not " + trial.subject + " " +
           trial.motion;
  if (trial.frames.size() != reference.frames.size() ||
      !SameFrameRate(trial.frame_rate, reference.frame_rate)) {
    std::snprintf(buf, sizeof buf, "it has %zu frames at %g Hz, not %zu at %g Hz", reference.frames.size(),
                  reference.frame_rate, trial.frames.size(), trial.frame_rate);
    return buf;
  }
  if (trial.contact_frame != reference.contact_frame)
    return "its contact frame is " + std::to_string(reference.contact_frame) + ", not " +
           std::to_string(trial.contact_frame);
  constexpr double kStampTolerance = 1e-6;  // s
  if (!trial.frames.empty() &&
      (std::abs(trial.frames.front().t - reference.frames.front().t) > kStampTolerance ||
       std::abs(trial.frames.back().t - reference.frames.back().t) > kStampTolerance)) {
    std::snprintf(buf, sizeof buf, "its frames span %g to %g s, not %g to %g s", reference.frames.front().t,
                  reference.frames.back().t, trial.frames.front().t, trial.frames.back().t);
    return buf;
  }
  return "";
}

OnsetAgreement MeasureOnsets(const std::vector<Trial>& trials, const std::vector<Trial>& references,
                             const OnsetConfig& config, const OnsetTolerance& tolerance) {
  if (trials.size() != references.size())
    throw std::invalid_argument("onsets: " + std::to_string(trials.size()) + " trials but " +
                                std::to_string(references.size()) + " references");
  OnsetAgreement a;
  double offset_sum = 0;
  for (size_t i = 0; i < trials.size(); ++i) {
    const Trial& t = trials[i];
    const std::string mismatch = ReferenceMismatch(t, references[i]);
    if (!mismatch.empty())
      throw std::invalid_argument("onsets: the reference of trial " + std::to_string(i) + " (" + t.subject +
                                  " " + t.motion + "): " + mismatch);
    ++a.trials;
    const int detected = DetectedOnset(t, config);
    if (detected < 0) {
      ++a.not_found;
      continue;
    }
    const double frames_per_tolerance_frame = t.frame_rate / tolerance.frame_rate;
    const int offset = detected - OfflineOnset(references[i]);
    offset_sum += offset / frames_per_tolerance_frame;
    if (offset < -tolerance.early * frames_per_tolerance_frame)
      ++a.early;
    else if (offset > tolerance.late * frames_per_tolerance_frame)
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
