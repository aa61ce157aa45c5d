#include "gazecast/model/serving.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gazecast::model {

const char* Name(Component c) {
  switch (c) {
    case Component::kConstantVelocity:
      return "constant_velocity";
    case Component::kGazeReach:
      return "gaze_reach";
    case Component::kTimedReach:
      return "timed_reach";
    case Component::kGoalReach:
      return "goal_reach";
    case Component::kLearnedReach:
      return "learned_reach";
    case Component::kLearned:
      return "learned";
    case Component::kCount:
      break;
  }
  return "?";
}

const char* Name(GazeAgreement a) {
  switch (a) {
    case GazeAgreement::kNoGaze:
      return "no_gaze";
    case GazeAgreement::kAgrees:
      return "agrees";
    case GazeAgreement::kDisagrees:
      return "disagrees";
    case GazeAgreement::kCount:
      break;
  }
  return "?";
}

BlendWeights BlendSchedule::At(size_t frame) const {
  if (ramp_frames <= 0 || frame >= static_cast<size_t>(ramp_frames)) return far;
  const double t = static_cast<double>(frame) / ramp_frames;
  BlendWeights w;
  for (int c = 0; c < kComponents; ++c) w[c] = (1 - t) * near[c] + t * far[c];
  return w;
}

BlendSchedule RuleSchedule(GazeAgreement agreement) {
  BlendSchedule s;
  s.far[static_cast<int>(agreement == GazeAgreement::kNoGaze ? Component::kConstantVelocity
                                                             : Component::kGazeReach)] = 1.0;
  s.near = s.far;
  return s;
}

int ServingParams::LengthBucket(int input_frames) const {
  int bucket = 0;
  while (bucket + 1 < static_cast<int>(length_edges.size()) && input_frames >= length_edges[bucket + 1])
    ++bucket;
  return bucket;
}

const BlendSchedule& ServingParams::Schedule(int input_frames, GazeAgreement agreement, bool ood,
                                             bool label_known) const {
  return schedules.at(LengthBucket(input_frames))
      .at(static_cast<int>(agreement))
      .at(ood ? 1 : 0)
      .at(label_known ? 1 : 0);
}

CalibrationInput CalibrationFeatures(double raw, bool target_is_gazed, bool gaze_valid, int input_frames,
                                     bool ood) {
  const double p = std::clamp(raw, 1e-4, 1 - 1e-4);
  return {1.0,
          std::log(p / (1 - p)),
          target_is_gazed ? 1.0 : 0.0,
          gaze_valid ? 1.0 : 0.0,
          input_frames / 44.0,
          ood ? 1.0 : 0.0};
}

double Calibrated(const std::vector<double>& c, const CalibrationInput& x) {
  double z = 0;
  for (size_t i = 0; i < c.size() && i < x.size(); ++i) z += c[i] * x[i];
  return 1.0 / (1.0 + std::exp(-z));
}

namespace {

nlohmann::json WeightsJson(const BlendWeights& w) {
  nlohmann::json out = nlohmann::json::object();
  for (int c = 0; c < kComponents; ++c) out[Name(static_cast<Component>(c))] = w[c];
  return out;
}

BlendWeights WeightsFromJson(const nlohmann::json& j) {
  BlendWeights w;
  for (int c = 0; c < kComponents; ++c) w[c] = j.value(Name(static_cast<Component>(c)), 0.0);
  return w;
}

}  // namespace

nlohmann::json ToJson(const ServingParams& p) {
  nlohmann::json cells = nlohmann::json::array();
  for (size_t b = 0; b < p.schedules.size(); ++b)
    for (int a = 0; a < kAgreements; ++a)
      for (int ood = 0; ood < 2; ++ood)
        for (int known = 0; known < 2; ++known) {
          const BlendSchedule& s = p.schedules[b][a][ood][known];
          cells.push_back({{"length_bucket", b},
                           {"gaze", Name(static_cast<GazeAgreement>(a))},
                           {"out_of_distribution", ood == 1},
                           {"grasp_label_known", known == 1},
                           {"weights", WeightsJson(s.far)},
                           {"near_weights", WeightsJson(s.near)},
                           {"ramp_frames", s.ramp_frames}});
        }
  return {{"fitted", p.fitted},
          {"length_edges", p.length_edges},
          {"cells", cells},
          {"ood_threshold_m", p.ood_threshold_m},
          {"calibration", p.calibration},
          {"reach_peak_speed", p.reach_peak_speed},
          {"grasp_offsets", ToJson(p.grasp_offsets)},
          {"fit", p.fit}};
}

ServingParams ServingParamsFromJson(const nlohmann::json& j) {
  ServingParams p;
  p.fitted = j.at("fitted");
  p.length_edges = j.at("length_edges").get<std::vector<int>>();
  if (p.length_edges.empty()) throw std::invalid_argument("serving: no length buckets");
  p.schedules.resize(p.length_edges.size());
  for (const auto& cell : j.at("cells")) {
    const size_t b = cell.at("length_bucket");
    int a = 0;
    while (a < kAgreements && cell.at("gaze").get<std::string>() != Name(static_cast<GazeAgreement>(a))) ++a;
    const int ramp = cell.value("ramp_frames", 0);
    if (b >= p.schedules.size() || a == kAgreements || ramp < 0)
      throw std::invalid_argument("serving: bad cell " + cell.dump());
    BlendSchedule s;
    s.far = WeightsFromJson(cell.at("weights"));
    // files from before schedules hold one set of weights for every frame
    s.near = cell.contains("near_weights") ? WeightsFromJson(cell.at("near_weights")) : s.far;
    s.ramp_frames = ramp;
    auto& by_known = p.schedules[b][a][cell.at("out_of_distribution").get<bool>() ? 1 : 0];
    // files from before the known-label cells hold one cell for both
    if (cell.contains("grasp_label_known"))
      by_known[cell.at("grasp_label_known").get<bool>() ? 1 : 0] = s;
    else
      by_known = {s, s};
  }
  p.ood_threshold_m = j.at("ood_threshold_m");
  p.calibration = j.at("calibration").get<std::vector<double>>();
  p.reach_peak_speed = j.at("reach_peak_speed");
  // files from before grasp offsets reach for the centre
  if (j.contains("grasp_offsets")) p.grasp_offsets = GraspOffsetsFromJson(j.at("grasp_offsets"));
  p.fit = j.value("fit", nlohmann::json::object());
  return p;
}

}  // namespace gazecast::model
