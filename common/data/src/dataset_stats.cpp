#include "gazecast/data/dataset_stats.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "gazecast/core/kinematics.hpp"

namespace gazecast {
namespace {

// MediaPipe's 20 bones as (parent, child).
constexpr int kBones[20][2] = {{0, 1},   {1, 2},   {2, 3},  {3, 4},   {0, 5},   {5, 6},  {6, 7},
                               {7, 8},   {0, 9},   {9, 10}, {10, 11}, {11, 12}, {0, 13}, {13, 14},
                               {14, 15}, {15, 16}, {0, 17}, {17, 18}, {18, 19}, {19, 20}};

bool GazeOn(const Frame& f, const SceneObject& object) {
  return f.gaze_valid && object.DistanceTo(f.gaze) <= kGazeOnTargetRadius;
}

// The first frame of the last run of frames before contact in which valid gaze stays on a target
// (invalid samples, blinks, neither start nor break a run). -1 if gaze is not on a target at contact.
int GazeSettleFrame(const Trial& trial) {
  int settle = -1;
  for (int i = trial.contact_frame; i >= 0; --i) {
    const Frame& f = trial.frames[i];
    if (!f.gaze_valid) continue;
    bool on_target = false;
    for (int id : trial.target_ids) on_target = on_target || GazeOn(f, *trial.FindObject(id));
    if (!on_target) break;
    settle = i;
  }
  return settle;
}

double BoneSpread(const Trial& trial, Side side) {
  double sum_var = 0.0;
  for (const auto& bone : kBones) {
    double n = 0, mean = 0, m2 = 0;
    for (const auto& f : trial.frames) {
      if (!f.Tracked(side)) continue;
      const double len = (f.Joint(side, bone[1]) - f.Joint(side, bone[0])).norm();
      n += 1;
      const double delta = len - mean;
      mean += delta / n;
      m2 += delta * (len - mean);
    }
    if (n > 1) sum_var += m2 / (n - 1);
  }
  return std::sqrt(sum_var / 20.0);
}

double GazeAfterOnset(const Trial& trial, const SceneObject& target, int onset) {
  for (int i = onset; i <= trial.contact_frame; ++i)
    if (GazeOn(trial.frames[i], target)) return (i - onset) / trial.frame_rate;
  return -1.0;
}

// The largest horizontal distance of the track between `from` and `to` from the chord joining them.
double Bow(const std::vector<Eigen::Vector3d>& track, int from, int to) {
  const Eigen::Vector2d a = track[from].head<2>(), b = track[to].head<2>();
  const Eigen::Vector2d chord = b - a;
  if (chord.norm() < 1e-6) return 0.0;
  const Eigen::Vector2d normal = Eigen::Vector2d(-chord.y(), chord.x()).normalized();
  double bow = 0.0;
  for (int i = from; i <= to; ++i) bow = std::max(bow, std::abs((track[i].head<2>() - a).dot(normal)));
  return bow;
}

double GazeToOnset(const Trial& trial, const SceneObject& target, int onset) {
  const int first = std::max(0, onset - static_cast<int>(kGazeLookback * trial.frame_rate));
  for (int i = first; i <= onset; ++i)
    if (GazeOn(trial.frames[i], target)) return (onset - i) / trial.frame_rate;
  return -1.0;
}

bool HasPinchGrip(const std::string& motion) {
  return motion != "move_paper" && motion != "write_on_paper";
}

}  // namespace

TrialMeasures MeasureTrial(const Trial& trial) {
  TrialMeasures m;
  const double fps = trial.frame_rate;
  for (Side side : {Side::kLeft, Side::kRight}) {
    if (!UsesHand(trial.hands, side)) continue;
    const auto wrist = SmoothedTrack(trial, side, joint::kWrist);
    const auto wrist_speed = Speeds(wrist, fps);
    const int peak = ArgMax(wrist_speed, 0, trial.contact_frame + 1);
    const int onset = MotionOnsetFrame(wrist_speed, peak);
    ReachMeasures r;
    r.duration = (trial.contact_frame - onset) / fps;
    r.peak_wrist_speed = wrist_speed[peak];
    const SceneObject& target = *trial.FindObject(trial.TargetOf(side));
    r.gaze_to_onset = GazeToOnset(trial, target, onset);
    if (r.gaze_to_onset < 0) r.gaze_after_onset = GazeAfterOnset(trial, target, onset);
    r.peak_fraction =
        trial.contact_frame > onset ? static_cast<double>(peak - onset) / (trial.contact_frame - onset) : 0.0;
    r.path_bow = Bow(wrist, onset, trial.contact_frame);
    r.rest_height = wrist[onset].z();
    if (HasPinchGrip(trial.motion) && trial.contact_frame > onset) {
      const auto thumb = SmoothedTrack(trial, side, joint::kThumbTip, 3);
      const auto index = SmoothedTrack(trial, side, joint::kIndexTip, 3);
      std::vector<double> aperture;
      for (size_t i = 0; i < thumb.size(); ++i) aperture.push_back((thumb[i] - index[i]).norm());
      r.aperture_peak_fraction =
          static_cast<double>(ArgMax(aperture, onset, trial.contact_frame + 1) - onset) /
          (trial.contact_frame - onset);
    }
    m.reaches.push_back(r);
    m.bone_length_spread = std::max(m.bone_length_spread, BoneSpread(trial, side));
  }
  const int settle = GazeSettleFrame(trial);
  if (settle >= 0) m.gaze_lead = (trial.contact_frame - settle) / fps;
  return m;
}

Range Summarise(std::vector<double> values) {
  Range r;
  r.count = values.size();
  if (values.empty()) return r;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  r.min = values.front();
  r.max = values.back();
  r.median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  return r;
}

DatasetSummary SummariseDataset(const std::vector<Trial>& trials) {
  DatasetSummary s;
  std::set<std::string> subjects;
  std::vector<double> duration, speed, lead, to_onset, after_onset, spread, aperture, peak_fraction, bow,
      rest;
  size_t hand_frames = 0, tracked_hand_frames = 0, valid_gaze = 0;
  for (const Trial& t : trials) {
    ++s.trials;
    subjects.insert(t.subject);
    ++s.trials_per_motion[t.motion];
    ++s.trials_per_hands[ToString(t.hands)];
    ++s.trials_per_source[t.source];
    s.frames += t.frames.size();
    for (const auto& f : t.frames) {
      hand_frames += 2;
      tracked_hand_frames += f.tracked[0] + f.tracked[1];
      valid_gaze += f.gaze_valid;
    }
    const TrialMeasures m = MeasureTrial(t);
    for (const auto& r : m.reaches) {
      duration.push_back(r.duration);
      speed.push_back(r.peak_wrist_speed);
      if (r.aperture_peak_fraction >= 0.0) aperture.push_back(r.aperture_peak_fraction);
      peak_fraction.push_back(r.peak_fraction);
      bow.push_back(r.path_bow);
      rest.push_back(r.rest_height);
      if (r.gaze_to_onset >= 0.0)
        to_onset.push_back(r.gaze_to_onset);
      else
        ++s.reaches_without_gaze;
      if (r.gaze_after_onset >= 0.0) after_onset.push_back(r.gaze_after_onset);
    }
    if (m.gaze_lead >= 0.0) lead.push_back(m.gaze_lead);
    spread.push_back(m.bone_length_spread);
  }
  s.subjects = subjects.size();
  s.reach_duration = Summarise(duration);
  s.peak_wrist_speed = Summarise(speed);
  s.gaze_lead = Summarise(lead);
  s.gaze_to_onset = Summarise(to_onset);
  s.bone_length_spread = Summarise(spread);
  s.aperture_peak_fraction = Summarise(aperture);
  s.gaze_after_onset = Summarise(after_onset);
  s.peak_fraction = Summarise(peak_fraction);
  s.path_bow = Summarise(bow);
  s.rest_height = Summarise(rest);
  s.tracked_fraction = hand_frames ? static_cast<double>(tracked_hand_frames) / hand_frames : 0.0;
  s.gaze_valid_fraction = s.frames ? static_cast<double>(valid_gaze) / s.frames : 0.0;
  return s;
}

nlohmann::json SummaryToJson(const DatasetSummary& s) {
  auto range = [](const Range& r) {
    return nlohmann::json{{"median", r.median}, {"min", r.min}, {"max", r.max}, {"count", r.count}};
  };
  return nlohmann::json{{"trials", s.trials},
                        {"subjects", s.subjects},
                        {"frames", s.frames},
                        {"trials_per_motion", s.trials_per_motion},
                        {"trials_per_hands", s.trials_per_hands},
                        {"trials_per_source", s.trials_per_source},
                        {"reach_duration_s", range(s.reach_duration)},
                        {"peak_wrist_speed_mps", range(s.peak_wrist_speed)},
                        {"gaze_lead_s", range(s.gaze_lead)},
                        {"gaze_to_onset_s", range(s.gaze_to_onset)},
                        {"reaches_without_gaze", s.reaches_without_gaze},
                        {"gaze_after_onset_s", range(s.gaze_after_onset)},
                        {"velocity_peak_fraction", range(s.peak_fraction)},
                        {"path_bow_m", range(s.path_bow)},
                        {"rest_height_m", range(s.rest_height)},
                        {"bone_length_spread_m", range(s.bone_length_spread)},
                        {"aperture_peak_fraction", range(s.aperture_peak_fraction)},
                        {"tracked_fraction", s.tracked_fraction},
                        {"gaze_valid_fraction", s.gaze_valid_fraction}};
}

}  // namespace gazecast
