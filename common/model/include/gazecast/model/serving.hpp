// How the served forecast combines the learned model with the simple rules (predict/served_predictor.hpp),
// fitted on validation trials, the grasp offsets on training reaches too (eval/serving_fit.hpp), and stored
// in the model file. A forecast falls in one cell by its input length, by whether the learned forecast names
// the object nearest the gaze, by whether its input is out of distribution and by whether the grasp offsets
// hold the gazed object's label; each cell holds the convex weights of the forecasts it blends along the
// forecast's frames. The named target's probability is a logistic calibration of the raw one.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <vector>

#include "gazecast/core/grasp_offsets.hpp"

namespace gazecast::model {

// The forecasts the served one blends, in this order.
enum class Component {
  kConstantVelocity,
  kGazeReach,
  kTimedReach,
  kGoalReach,
  kLearnedReach,
  kLearned,
  kCount
};
constexpr int kComponents = static_cast<int>(Component::kCount);
const char* Name(Component c);
using BlendWeights = std::array<double, kComponents>;

// A cell's weights over the forecast's frames: `near` at its first frame, moving linearly to `far` at frame
// `ramp_frames` and `far` from there on (ramp 0: `far` throughout). The near frames can trust what the
// observed motion says, the far ones where the reach is going.
struct BlendSchedule {
  BlendWeights near{}, far{};
  int ramp_frames = 0;

  BlendWeights At(size_t frame) const;
  bool operator==(const BlendSchedule& o) const {
    return near == o.near && far == o.far && ramp_frames == o.ramp_frames;
  }
};

enum class GazeAgreement { kNoGaze, kAgrees, kDisagrees, kCount };
constexpr int kAgreements = static_cast<int>(GazeAgreement::kCount);
const char* Name(GazeAgreement a);

// The simple rule alone for every frame: constant velocity without gaze, else the gaze reach.
BlendSchedule RuleSchedule(GazeAgreement agreement);

// A length bucket's schedules: [agreement][out of distribution][gazed label known to the grasp offsets].
using BucketSchedules = std::array<std::array<std::array<BlendSchedule, 2>, 2>, kAgreements>;

struct ServingParams {
  bool fitted = false;
  std::vector<int> length_edges = {8, 12, 16, 24, 32};  // bucket i: [edges[i], edges[i + 1]), the last open
  std::vector<BucketSchedules> schedules;               // by length bucket
  double ood_threshold_m =
      0.0;  // input reconstruction palm error beyond which a forecast is out of distribution
  std::vector<double>
      calibration;  // logistic coefficients over CalibrationFeatures; empty: the raw probability
  double reach_peak_speed = 0.85;  // m/s, the gaze reach rule's
  GraspOffsets grasp_offsets;  // where the timed reach puts the palm on the gazed object; none: its centre
  nlohmann::json fit = nlohmann::json::object();  // what the fit measured and fitted on

  int LengthBucket(int input_frames) const;
  const BlendSchedule& Schedule(int input_frames, GazeAgreement agreement, bool out_of_distribution,
                                bool label_known) const;
};

// The features of the target calibration: bias, logit of the raw probability, whether the blended target is
// the gazed object, whether gaze is valid, the input length / 44, out of distribution.
constexpr int kCalibrationFeatures = 6;
using CalibrationInput = std::array<double, kCalibrationFeatures>;
CalibrationInput CalibrationFeatures(double raw_probability, bool target_is_gazed, bool gaze_valid,
                                     int input_frames, bool out_of_distribution);
double Calibrated(const std::vector<double>& coefficients, const CalibrationInput& features);

nlohmann::json ToJson(const ServingParams& p);
ServingParams ServingParamsFromJson(const nlohmann::json& j);  // throws nlohmann::json::exception

}  // namespace gazecast::model
