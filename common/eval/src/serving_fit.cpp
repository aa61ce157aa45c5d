#include "gazecast/eval/serving_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>

#include "gazecast/core/kinematics.hpp"
#include "gazecast/core/trial_window.hpp"
#include "gazecast/eval/grasp_fit.hpp"
#include "gazecast/eval/metrics.hpp"
#include "gazecast/predict/served_predictor.hpp"

namespace gazecast::eval {

using model::BlendSchedule;
using model::BlendWeights;
using model::Component;
using model::kComponents;

namespace {

using Palms = Eigen::Matrix<double, 6, 1>;  // both hands' palm positions

Palms PalmsOf(const Pose& p) {
  Palms out;
  out << PalmPosition(p, Side::kLeft), PalmPosition(p, Side::kRight);
  return out;
}

double Error(const Palms& a, const Palms& b) {
  return 0.5 * ((a.head<3>() - b.head<3>()).norm() + (a.tail<3>() - b.tail<3>()).norm());
}

using ComponentPalms = Eigen::Matrix<double, 6, kComponents>;  // each forecast's palms at one frame

// One validation window: each forecast's palms and the truth's over the ground-truth horizon.
struct Window {
  ServedParts parts;
  const TestTrial* trial = nullptr;
  std::vector<ComponentPalms> palms;
  std::vector<Palms> truth;
  int bucket = 0, agreement = 0;
  bool ood = false, label_known = false;
};

// A schedule's weights at each frame 0 .. frames-1, normalised as Blend normalises them.
std::vector<Eigen::Matrix<double, kComponents, 1>> PerFrame(const BlendSchedule& s, size_t frames) {
  std::vector<Eigen::Matrix<double, kComponents, 1>> out(frames);
  for (size_t k = 0; k < frames; ++k) {
    const BlendWeights w = s.At(k);
    out[k] = Eigen::Map<const Eigen::Matrix<double, kComponents, 1>>(w.data());
    out[k] /= out[k].sum();
  }
  return out;
}

// The mean of the end-pose and average errors.
double BlendedError(const Window& w, const std::vector<Eigen::Matrix<double, kComponents, 1>>& weights) {
  const size_t horizon = w.truth.size();
  double sum = 0, end = 0;
  for (size_t k = 0; k < horizon; ++k) {
    const double e = Error(w.palms[k] * weights[k], w.truth[k]);
    sum += e;
    if (k + 1 == horizon) end = e;
  }
  return 0.5 * (end + sum / horizon);
}

double BlendedError(const Window& w, const BlendSchedule& s) {
  return BlendedError(w, PerFrame(s, w.truth.size()));
}

// The forecasts with no network in them: what an out-of-distribution input may weigh. The timed reach's
// grasp offsets are medians of where this data's palms rest, but they are geometry, not a network, and
// they hold up where the networks do not (docs/model.md, known and unknown labels).
bool IsRule(int component) {
  return component == static_cast<int>(Component::kConstantVelocity) ||
         component == static_cast<int>(Component::kGazeReach) ||
         component == static_cast<int>(Component::kTimedReach);
}

// Every convex combination with weights on a grid of `step` (rules only: those with a network zero).
std::vector<BlendWeights> Simplex(double step, bool rules_only) {
  const int steps = static_cast<int>(std::lround(1.0 / step));
  std::vector<BlendWeights> out;
  BlendWeights w{};
  std::function<void(int, int)> fill = [&](int component, int left) {
    if (component == kComponents - 1) {
      w[component] = left * step;
      if (!rules_only || IsRule(component) || left == 0) out.push_back(w);
      return;
    }
    for (int k = 0; k <= left; ++k) {
      if (rules_only && !IsRule(component) && k > 0) break;
      w[component] = k * step;
      fill(component + 1, left - k);
    }
  };
  fill(0, steps);
  return out;
}

struct CellFit {
  BlendSchedule schedule;
  double error = INFINITY;
  int windows = 0;
};

class CellObjective {
 public:
  explicit CellObjective(std::vector<const Window*> windows) : windows_(std::move(windows)) {
    for (const Window* w : windows_) longest_ = std::max(longest_, w->truth.size());
  }
  double MeanError(const BlendSchedule& s) const {
    const auto weights = PerFrame(s, longest_);
    double sum = 0;
    for (const Window* w : windows_) sum += BlendedError(*w, weights);
    return sum / windows_.size();
  }
  int Windows() const { return static_cast<int>(windows_.size()); }

 private:
  std::vector<const Window*> windows_;
  size_t longest_ = 1;
};

// Which weights of a schedule a search moves.
enum class Part { kBoth, kNear, kFar };

void Set(Part part, const BlendWeights& w, BlendSchedule* s) {
  if (part != Part::kFar) s->near = w;
  if (part != Part::kNear) s->far = w;
}

// From `fit`, moves weight between two components of `part` in steps of `delta`, halved down to `smallest`,
// while that lowers the error.
void Refine(const CellObjective& objective, Part part, double delta, double smallest, bool rules_only,
            CellFit* fit) {
  for (; delta >= smallest; delta /= 2)
    for (bool improved = true; improved;) {
      improved = false;
      for (int from = 0; from < kComponents; ++from)
        for (int to = 0; to < kComponents; ++to) {
          BlendWeights w = part == Part::kNear ? fit->schedule.near : fit->schedule.far;
          if (from == to || w[from] < delta - 1e-12 || (rules_only && !IsRule(to))) continue;
          w[from] -= delta, w[to] += delta;
          if (w[from] < 1e-12) w[from] = 0;  // not a rounding error's -1e-17
          BlendSchedule s = fit->schedule;
          Set(part, w, &s);
          if (const double e = objective.MeanError(s); e < fit->error - 1e-12)
            fit->error = e, fit->schedule = s, improved = true;
        }
    }
}

// The best grid point of one set of weights for every frame, refined; then, for each ramp length, near and
// far weights moved apart from it in turn. The ramp is kept only where it lowers the error.
CellFit Best(const CellObjective& objective, const std::vector<BlendWeights>& grid,
             const ServingFitOptions& o, bool rules_only) {
  CellFit flat;
  flat.windows = objective.Windows();
  for (const BlendWeights& w : grid) {
    const BlendSchedule s{w, w, 0};
    if (const double e = objective.MeanError(s); e < flat.error) flat.error = e, flat.schedule = s;
  }
  Refine(objective, Part::kBoth, o.weight_step / 2, o.weight_step / 8, rules_only, &flat);
  CellFit best = flat;
  for (int ramp : o.ramp_frames) {
    CellFit fit = flat;
    fit.schedule.ramp_frames = ramp;
    for (int sweep = 0; sweep < 2; ++sweep)
      for (Part part : {Part::kNear, Part::kFar})
        Refine(objective, part, o.weight_step, o.weight_step / 8, rules_only, &fit);
    if (fit.error < best.error - 1e-9) best = fit;
  }
  return best;
}

// Logistic regression by Newton's method with a little L2 on the non-bias coefficients.
std::vector<double> FitLogistic(const std::vector<std::vector<double>>& x, const std::vector<double>& y) {
  const int d = static_cast<int>(x.front().size());
  Eigen::VectorXd beta = Eigen::VectorXd::Zero(d);
  for (int iteration = 0; iteration < 50; ++iteration) {
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(d);
    Eigen::MatrixXd hessian = Eigen::MatrixXd::Zero(d, d);
    for (size_t i = 0; i < x.size(); ++i) {
      const Eigen::Map<const Eigen::VectorXd> xi(x[i].data(), d);
      const double p = 1.0 / (1.0 + std::exp(-beta.dot(xi)));
      gradient += (p - y[i]) * xi;
      hessian += p * (1 - p) * xi * xi.transpose();
    }
    for (int j = 1; j < d; ++j) gradient(j) += 1e-3 * beta(j), hessian(j, j) += 1e-3;
    hessian.diagonal().array() += 1e-9;
    const Eigen::VectorXd step = hessian.ldlt().solve(gradient);
    beta -= step;
    if (step.norm() < 1e-8) break;
  }
  return std::vector<double>(beta.data(), beta.data() + d);
}

}  // namespace

model::ServingParams FitServing(const model::ForecastModel& m, const std::vector<Trial>& validation,
                                const ServingFitOptions& o, const std::vector<Trial>& training) {
  model::ServingParams params;
  params.reach_peak_speed = m.serving.reach_peak_speed;
  int without_reach = 0;
  const std::vector<TestTrial> trials = PrepareTestTrials(validation, m.onset, &without_reach);
  int training_with_reach = 0;
  std::vector<ReachOffset> reaches = ReachOffsets(training, m.onset, &training_with_reach);
  const std::vector<ReachOffset> validation_reaches = ReachOffsets(trials);
  reaches.insert(reaches.end(), validation_reaches.begin(), validation_reaches.end());
  params.grasp_offsets = FitGraspOffsets(reaches);
  const std::shared_ptr<const model::ForecastModel> shared(&m, [](const model::ForecastModel*) {});
  const ServedPredictor served(shared, params.grasp_offsets);
  // The timed reach of a window as a new object would get it (offsets fitted without its gazed object's
  // label) and as a new person reaching for a known object would (without its subject's reaches).
  std::map<LeftOut, std::unique_ptr<const ServedPredictor>> timed_reaches;
  const auto timed_reach = [&](const PredictorInput& input, const LeftOut& left_out) {
    auto& p = timed_reaches[left_out];
    if (!p) p = std::make_unique<const ServedPredictor>(shared, FitGraspOffsets(reaches, left_out));
    return std::make_pair(p->TimedReach(input), p->Grasp().Knows(GazedObject(input.frames, input.objects)));
  };

  std::vector<Window> windows;
  std::vector<double> errors;  // each input's once
  const auto add_window = [&](const TestTrial& t, int n, const ServedParts& parts) {
    Window w;
    w.trial = &t;
    w.parts = parts;
    const int first = t.onset + n, contact = t.trial->contact_frame;
    const int rows = static_cast<int>(t.truth.size());
    for (int k = 0; first + k <= contact; ++k) {
      w.truth.push_back(PalmsOf(t.truth[std::clamp(first + k, 0, rows - 1)].joints));
      ComponentPalms palms;
      for (int c = 0; c < kComponents; ++c) {
        const auto& frames = w.parts.forecasts[c].frames;
        palms.col(c) = PalmsOf(frames[std::min<size_t>(k, frames.size() - 1)]);
      }
      w.palms.push_back(palms);
    }
    w.bucket = params.LengthBucket(n);
    w.agreement = static_cast<int>(w.parts.agreement);
    w.label_known = w.parts.gazed_label_known;
    windows.push_back(std::move(w));
  };
  for (const TestTrial& t : trials)
    for (int n : o.input_frames)
      for (bool gaze : {true, false}) {  // each window also without its gaze, for the cells of no gaze
        if (!Counts(t, n, 0)) continue;
        PredictorInput input = TrialWindow(*t.trial, t.onset, n);
        if (!gaze)
          for (Frame& f : input.frames) f.gaze_valid = false, f.gaze.setZero();
        ServedParts parts = served.Parts(input);
        errors.push_back(parts.input_reconstruction_error);
        const SceneObject* gazed = GazedObject(input.frames, input.objects);
        if (!gazed) {
          add_window(t, n, parts);
          continue;
        }
        for (const LeftOut& left_out : {LeftOut{gazed->label, ""}, LeftOut{"", t.trial->subject}}) {
          auto [forecast, known] = timed_reach(input, left_out);
          // Without its subject's reaches the label may be unknown too: then the first copy stands for it.
          if (!left_out.subject.empty() && !known) continue;
          parts.forecasts[static_cast<int>(Component::kTimedReach)] = std::move(forecast);
          parts.gazed_label_known = known;
          add_window(t, n, parts);
        }
      }
  if (windows.empty())
    throw std::invalid_argument("serving fit: no validation window (no trial with a reach)");

  std::sort(errors.begin(), errors.end());
  params.ood_threshold_m =
      errors[std::min(errors.size() - 1, static_cast<size_t>(o.ood_quantile * errors.size()))];
  for (Window& w : windows)
    w.parts.out_of_distribution = w.ood = w.parts.input_reconstruction_error > params.ood_threshold_m;

  const std::vector<BlendWeights> all = Simplex(o.weight_step, false), rules = Simplex(o.weight_step, true);
  const int buckets = static_cast<int>(params.length_edges.size());
  params.schedules.assign(buckets, {});
  constexpr int kNoGaze = static_cast<int>(model::GazeAgreement::kNoGaze);
  // The windows of the same gaze state (seen or not) and label knowledge as agreement `a` in bucket `b`
  // and, until there are enough, in the buckets next to it, nearest first.
  const auto same_gaze_state = [&](int b, int a, bool known, bool widen) {
    std::vector<const Window*> out;
    const auto take = [&](int bucket) {
      for (const Window& w : windows)
        if (w.bucket == bucket && (w.agreement == kNoGaze) == (a == kNoGaze) && w.label_known == known)
          out.push_back(&w);
    };
    take(b);
    for (int distance = 1; widen && distance < buckets && static_cast<int>(out.size()) < o.min_cell_windows;
         ++distance)
      take(b - distance), take(b + distance);  // a bucket outside the range has no windows
    return out;
  };
  nlohmann::json cells = nlohmann::json::array();
  for (int b = 0; b < buckets; ++b)
    for (int a = 0; a < model::kAgreements; ++a)
      for (int ood = 0; ood < 2; ++ood)
        for (int known = 0; known < 2; ++known) {
          auto& schedule = params.schedules[b][a][ood][known];
          if (a == kNoGaze && known == 1) {  // no gazed object, no label to know
            schedule = params.schedules[b][a][ood][0];
            continue;
          }
          // Out-of-distribution cells learn from every window of their bucket, gaze state and label
          // knowledge, with only the forecasts that have no network in them (IsRule). A cell with too few
          // windows takes those of its bucket with the same gaze state (seen or not), else those of the
          // nearest buckets too, else (a known-label cell) its unknown-label cell's weights.
          std::vector<const Window*> cell;
          for (const Window& w : windows)
            if (w.bucket == b && w.agreement == a && w.label_known == known && (ood == 1 || !w.ood))
              cell.push_back(&w);
          const auto& grid = ood == 1 ? rules : all;
          CellFit fit;
          const char* source = "cell";
          const auto enough = [&](const std::vector<const Window*>& v) {
            return static_cast<int>(v.size()) >= o.min_cell_windows;
          };
          if (enough(cell)) {
            fit = Best(CellObjective(cell), grid, o, ood == 1);
          } else if (const auto bucket = same_gaze_state(b, a, known, false); enough(bucket)) {
            fit = Best(CellObjective(bucket), grid, o, ood == 1);
            source = "length bucket";
          } else if (const auto near = same_gaze_state(b, a, known, true); enough(near)) {
            fit = Best(CellObjective(near), grid, o, ood == 1);
            source = "nearest length buckets";
          } else {
            // A known-label cell without enough windows (too few reaches of each label to know one
            // without its subject's) takes the unknown-label cell's weights.
            fit.schedule = known == 1 ? params.schedules[b][a][ood][0]
                                      : model::RuleSchedule(static_cast<model::GazeAgreement>(a));
            fit.error = 0;
            for (const Window* w : cell) fit.error += BlendedError(*w, fit.schedule) / cell.size();
            source = known == 1 ? "unknown-label cell" : "rule";
          }
          schedule = fit.schedule;
          double reach = 0;
          for (const Window* w : cell)
            reach += BlendedError(*w, model::RuleSchedule(static_cast<model::GazeAgreement>(a)));
          cells.push_back({{"length_bucket", b},
                           {"gaze", model::Name(static_cast<model::GazeAgreement>(a))},
                           {"out_of_distribution", ood == 1},
                           {"grasp_label_known", known == 1},
                           {"windows", cell.size()},
                           {"fitted_on", source},
                           {"ramp_frames", fit.schedule.ramp_frames},
                           {"error_m", fit.error},
                           {"rule_error_m", cell.empty() ? 0.0 : reach / cell.size()}});
        }
  params.fitted = true;

  std::vector<std::vector<double>> features;
  std::vector<double> labels;
  for (const Window& w : windows) {
    const Forecast f =
        Blend(w.parts, params.Schedule(w.parts.input_frames, w.parts.agreement, w.ood, w.label_known),
              w.trial->trial->objects, w.trial->trial->frame_rate);
    if (f.target_object_id < 0) continue;
    const model::CalibrationInput x = model::CalibrationFeatures(
        f.target_probability, f.target_object_id == w.parts.gazed_object_id,
        w.parts.agreement != model::GazeAgreement::kNoGaze, w.parts.input_frames, w.ood);
    features.emplace_back(x.begin(), x.end());
    labels.push_back(NamesATarget(*w.trial, f.target_object_id) ? 1.0 : 0.0);
  }
  if (!features.empty()) params.calibration = FitLogistic(features, labels);
  params.fit = {{"validation_trials", validation.size()},
                {"trials_without_reach", without_reach},
                {"grasp_offset_trials", training_with_reach + trials.size()},
                {"windows", windows.size()},
                {"cells", cells}};
  return params;
}

}  // namespace gazecast::eval
