#include "gazecast/data/aria/importer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "gazecast/core/held_frames.hpp"
#include "gazecast/core/trial_io.hpp"
#include "gazecast/data/aria/device_cpf.hpp"

namespace gazecast::aria {
namespace {

namespace fs = std::filesystem;
using HandVector = Eigen::Matrix<double, kHandDims, 1>;

std::string FirstExisting(const fs::path& dir, const std::vector<std::string>& candidates) {
  for (const auto& name : candidates)
    if (fs::is_regular_file(dir / name)) return (dir / name).string();
  return "";
}

std::string FirstMatching(const fs::path& dir, const std::string& prefix) {
  if (!fs::is_directory(dir)) return "";
  std::vector<std::string> matches;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.rfind(prefix, 0) == 0 && entry.path().extension() == ".csv")
      matches.push_back(entry.path().string());
  }
  std::sort(matches.begin(), matches.end());
  return matches.empty() ? "" : matches.front();
}

std::string UsRange(std::int64_t first_us, std::int64_t last_us) {
  char text[96];
  std::snprintf(text, sizeof(text), "[%.6f, %.6f] s", first_us * 1e-6, last_us * 1e-6);
  return text;
}

// A stream of timestamped values, some missing (untracked hand, gaze without a device pose), that can be
// asked for its value at any time.
template <typename Value>
class TimedSamples {
 public:
  void Add(double time_us, std::optional<Value> value) {
    times_us_.push_back(time_us);
    values_.push_back(std::move(value));
  }
  bool Empty() const { return times_us_.empty(); }

  // Interpolated between the neighbours of `time_us` when both are present and at most `max_gap_us` apart;
  // otherwise the nearer present neighbour if within max_gap_us / 2; otherwise nullopt.
  std::optional<Value> At(double time_us, double max_gap_us) const {
    const size_t after = std::upper_bound(times_us_.begin(), times_us_.end(), time_us) - times_us_.begin();
    if (after > 0 && times_us_[after - 1] == time_us) return values_[after - 1];
    const bool has_before = after > 0 && values_[after - 1].has_value();
    const bool has_after = after < times_us_.size() && values_[after].has_value();
    if (has_before && has_after && times_us_[after] - times_us_[after - 1] <= max_gap_us) {
      const double alpha = (time_us - times_us_[after - 1]) / (times_us_[after] - times_us_[after - 1]);
      return Value((1.0 - alpha) * *values_[after - 1] + alpha * *values_[after]);
    }
    const double before_distance = has_before ? time_us - times_us_[after - 1] : INFINITY;
    const double after_distance = has_after ? times_us_[after] - time_us : INFINITY;
    if (std::min(before_distance, after_distance) > 0.5 * max_gap_us) return std::nullopt;
    return before_distance <= after_distance ? values_[after - 1] : values_[after];
  }

 private:
  std::vector<double> times_us_;
  std::vector<std::optional<Value>> values_;
};

HandVector FlattenWorldJoints(const TrackedHand& hand, const Eigen::Isometry3d& world_from_device) {
  const MediaPipeJoints joints = MediaPipeFromAria(hand.landmarks_device);
  HandVector flat;
  for (int j = 0; j < kJointsPerHand; ++j) flat.segment<3>(3 * j) = world_from_device * joints[j];
  return flat;
}

double MedianInterval(const std::vector<double>& times_us) {
  std::vector<double> intervals;
  for (size_t i = 1; i < times_us.size(); ++i) intervals.push_back(times_us[i] - times_us[i - 1]);
  std::nth_element(intervals.begin(), intervals.begin() + intervals.size() / 2, intervals.end());
  return intervals[intervals.size() / 2];
}

}  // namespace

size_t ImportReport::SkippedRows() const {
  size_t total = 0;
  for (const auto& f : files) total += f.skipped_rows.size();
  return total;
}

AriaInputPaths FindMpsFiles(const std::string& mps_dir) {
  const fs::path dir(mps_dir);
  if (!fs::is_directory(dir)) throw ImportError(mps_dir + ": not a folder");
  AriaInputPaths paths;
  // A folder holds one gaze model's output; the vergence and Gen2 files carry depth or eye rays, so they win.
  paths.eye_gaze = FirstExisting(dir / "eye_gaze", {"personalized_eye_gaze.csv", "general_eye_gaze.csv"});
  if (paths.eye_gaze.empty())
    paths.eye_gaze = FirstExisting(dir / "eye_gaze_vergence", {"generalized_gaze.csv"});
  if (paths.eye_gaze.empty())
    paths.eye_gaze = FirstExisting(
        dir / "eye_gaze", {"generalized_gaze.csv", "calibrated_eye_gaze.csv", "generalized_eye_gaze.csv"});
  paths.hand_tracking = FirstExisting(
      dir / "hand_tracking",
      {"hand_tracking_results.csv", "hand_tracking_results_v2.csv", "hand_tracking_results_v1.csv"});
  paths.wrist_and_palm =
      FirstExisting(dir / "hand_tracking", {"wrist_and_palm_poses.csv", "wrist_and_palm_poses_v2.csv"});
  for (const char* sub : {"slam", "trajectory"}) {
    if (!paths.trajectory.empty()) break;
    paths.trajectory = FirstExisting(dir / sub, {"closed_loop_trajectory.csv"});
    if (paths.trajectory.empty()) paths.trajectory = FirstMatching(dir / sub, "closed_loop_trajectory");
  }
  return paths;
}

ImportResult ImportAria(const AriaInputPaths& paths, const ImportOptions& options) {
  if (paths.annotation.empty()) throw ImportError("an annotation file is required");
  if (paths.hand_tracking.empty()) throw ImportError("a hand tracking results file is required");
  if (paths.trajectory.empty() && !options.device_is_world)
    throw ImportError("a closed-loop trajectory is required (or declare the device frame the world frame)");
  const Annotation annotation = ReadAnnotation(paths.annotation);
  ImportReport report;
  const HandTrackingData hands = ReadHandTracking(paths.hand_tracking, options.bad_rows);
  report.files.push_back(hands.report);
  std::optional<EyeGazeData> gaze;
  if (!paths.eye_gaze.empty()) {
    gaze = ReadEyeGaze(paths.eye_gaze, options.bad_rows);
    report.files.push_back(gaze->report);
  }
  if (!paths.wrist_and_palm.empty()) {
    const WristAndPalmData wrist_and_palm = ReadWristAndPalmPoses(paths.wrist_and_palm, options.bad_rows);
    report.files.push_back(wrist_and_palm.report);
    report.wrist_and_palm_version = wrist_and_palm.version;
    report.wrist_and_palm_samples = wrist_and_palm.samples.size();
  }
  std::optional<ClosedLoopTrajectory> trajectory;
  if (!paths.trajectory.empty()) {
    ReadReport trajectory_report;
    trajectory = ClosedLoopTrajectory::Read(paths.trajectory, options.bad_rows, &trajectory_report);
    report.files.push_back(trajectory_report);
  }
  return AssembleTrial(annotation, hands, gaze, trajectory ? &*trajectory : nullptr, options,
                       std::move(report), paths.annotation);
}

ImportResult AssembleTrial(const Annotation& annotation, const HandTrackingData& hands,
                           const std::optional<EyeGazeData>& gaze, const ClosedLoopTrajectory* trajectory,
                           const ImportOptions& options, ImportReport report, const std::string& origin) {
  if (!trajectory && !options.device_is_world) throw ImportError("no trajectory given");
  if (trajectory && trajectory->Empty()) throw ImportError("the trajectory has no samples");
  if (!trajectory) report.notes.push_back("no trajectory: world frame = device frame");
  auto world_from_device = [&](double time_us) -> std::optional<Eigen::Isometry3d> {
    if (!trajectory) return Eigen::Isometry3d::Identity();
    return trajectory->WorldFromDevice(time_us);
  };
  report.hand_tracking_version = hands.version;
  report.hand_samples = hands.samples.size();

  std::vector<HandTrackingSample> hand_samples = hands.samples;
  std::stable_sort(hand_samples.begin(), hand_samples.end(),
                   [](const auto& a, const auto& b) { return a.timestamp_us < b.timestamp_us; });
  std::vector<double> sample_times_us;
  TimedSamples<HandVector> world_hands[2];
  for (const HandTrackingSample& s : hand_samples) {
    if ((annotation.window_start_us && s.timestamp_us < *annotation.window_start_us) ||
        (annotation.window_end_us && s.timestamp_us > *annotation.window_end_us)) {
      ++report.hand_samples_outside_window;
      continue;
    }
    if (!sample_times_us.empty() && s.timestamp_us == sample_times_us.back()) continue;
    const auto pose = world_from_device(static_cast<double>(s.timestamp_us));
    if (!pose) {
      ++report.hand_samples_outside_trajectory;
      continue;
    }
    sample_times_us.push_back(static_cast<double>(s.timestamp_us));
    for (int side = 0; side < 2; ++side) {
      const TrackedHand& hand = s.hands[side];
      world_hands[side].Add(
          sample_times_us.back(),
          hand.Tracked() ? std::optional<HandVector>(FlattenWorldJoints(hand, *pose)) : std::nullopt);
    }
  }
  if (sample_times_us.empty()) {
    std::string why = "no hand tracking sample is usable";
    if (!hand_samples.empty()) {
      why += ": hand samples span " +
             UsRange(hand_samples.front().timestamp_us, hand_samples.back().timestamp_us);
      if (trajectory)
        why += ", trajectory spans " + UsRange(trajectory->FirstTimeUs(), trajectory->LastTimeUs());
      if (annotation.window_start_us)
        why += ", annotation window " + UsRange(*annotation.window_start_us, *annotation.window_end_us);
      why += " (are the files from the same recording?)";
    }
    throw ImportError(why);
  }

  Trial trial;
  trial.subject = annotation.subject;
  trial.motion = annotation.motion;
  trial.hands = annotation.hands;
  trial.source = "aria";
  trial.objects = annotation.objects;
  trial.target_ids = annotation.target_ids;
  std::vector<double> frame_times_us;
  if (annotation.frame_rate) {
    trial.frame_rate = *annotation.frame_rate;
    const double period_us = 1e6 / trial.frame_rate;
    const double span_us = sample_times_us.back() - sample_times_us.front();
    for (long k = 0; k <= static_cast<long>(std::floor(span_us / period_us + 1e-9)); ++k)
      frame_times_us.push_back(sample_times_us.front() + k * period_us);
  } else {
    frame_times_us = sample_times_us;
    if (frame_times_us.size() > 1) {
      trial.frame_rate = 1e6 / MedianInterval(frame_times_us);
    } else {
      report.notes.push_back("a single hand sample: frame rate left at the default");
    }
  }

  const double max_hand_gap_us = options.max_hand_gap_s * 1e6;
  for (double time_us : frame_times_us) {
    Frame f;
    f.t = (time_us - frame_times_us.front()) * 1e-6;
    for (int side = 0; side < 2; ++side) {
      const auto joints = world_hands[side].At(time_us, max_hand_gap_us);
      f.tracked[side] = joints.has_value();
      if (joints) f.joints.segment<kHandDims>(side * kHandDims) = *joints;
    }
    trial.frames.push_back(f);
  }

  if (gaze) {
    report.gaze_layout = ToString(gaze->layout);
    report.gaze_samples = gaze->samples.size();
    const Eigen::Isometry3d device_from_cpf = annotation.device_from_cpf.value_or(DefaultDeviceFromCpf());
    std::vector<EyeGazeSample> gaze_samples = gaze->samples;
    std::stable_sort(gaze_samples.begin(), gaze_samples.end(),
                     [](const auto& a, const auto& b) { return a.timestamp_us < b.timestamp_us; });
    TimedSamples<Eigen::Vector3d> world_gaze;
    for (const EyeGazeSample& s : gaze_samples) {
      const double time_us = static_cast<double>(s.timestamp_us);
      const auto pose = world_from_device(time_us);
      if (!pose) {
        ++report.gaze_samples_outside_trajectory;
        continue;
      }
      bool at_default_depth = false;
      const Eigen::Vector3d point_cpf =
          GazePointCpf(s, gaze->layout, options.default_gaze_depth_m, &at_default_depth);
      if (at_default_depth) ++report.gaze_samples_at_default_depth;
      world_gaze.Add(time_us, Eigen::Vector3d(*pose * (device_from_cpf * point_cpf)));
    }
    for (size_t i = 0; i < trial.frames.size(); ++i) {
      const auto point =
          world_gaze.Empty() ? std::nullopt : world_gaze.At(frame_times_us[i], options.max_gaze_gap_s * 1e6);
      trial.frames[i].gaze_valid = point.has_value();
      if (point) trial.frames[i].gaze = *point;
    }
  } else {
    report.notes.push_back("no eye gaze file: every frame has gaze_valid = false");
  }

  // Every number in the trial finite; the flags say what was measured.
  HoldLastTracked(&trial.frames);

  if (annotation.contact_frame) {
    if (*annotation.contact_frame >= static_cast<int>(trial.frames.size()))
      throw ImportError(origin + ": contact_frame " + std::to_string(*annotation.contact_frame) +
                        " is past the last of the " + std::to_string(trial.frames.size()) + " frames");
    trial.contact_frame = *annotation.contact_frame;
  } else {
    const double contact_us = static_cast<double>(*annotation.contact_time_us);
    const double half_period_us = 0.5e6 / trial.frame_rate;
    if (contact_us < frame_times_us.front() - half_period_us ||
        contact_us > frame_times_us.back() + half_period_us)
      throw ImportError(origin + ": contact_time_us " + std::to_string(*annotation.contact_time_us) +
                        " is outside the imported frames " +
                        UsRange(static_cast<std::int64_t>(frame_times_us.front()),
                                static_cast<std::int64_t>(frame_times_us.back())));
    auto nearest = std::min_element(frame_times_us.begin(), frame_times_us.end(), [&](double a, double b) {
      return std::abs(a - contact_us) < std::abs(b - contact_us);
    });
    trial.contact_frame = static_cast<int>(nearest - frame_times_us.begin());
  }

  report.frames = trial.frames.size();
  for (const Frame& f : trial.frames) {
    for (int side = 0; side < 2; ++side) report.frames_tracked[side] += f.tracked[side] ? 1 : 0;
    report.frames_gaze_valid += f.gaze_valid ? 1 : 0;
  }
  for (Side side : {Side::kLeft, Side::kRight})
    if (UsesHand(trial.hands, side) && report.frames_tracked[static_cast<int>(side)] == 0)
      report.notes.push_back(std::string("the ") + (side == Side::kLeft ? "left" : "right") +
                             " hand takes part in the motion but is tracked in no frame");
  ValidateTrial(trial, origin);
  return {std::move(trial), std::move(report)};
}

}  // namespace gazecast::aria
