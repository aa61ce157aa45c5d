#include "gazecast/data/synth/generator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gazecast/core/rng.hpp"
#include "gazecast/data/synth/gaze_model.hpp"
#include "gazecast/data/synth/reach.hpp"
#include "gazecast/data/synth/scene.hpp"

namespace gazecast::synth {
namespace {

// Inside DESIGN.md's 0.6-1.2 s and 0.6-1.2 m/s, with room for what frame sampling and tracker noise add.
constexpr double kMinReachDuration = 0.68, kMaxReachDuration = 1.15;  // s
constexpr double kMinPeakSpeed = 0.68, kMaxPeakSpeed = 1.15;          // m/s
constexpr double kDropoutStartChance = 0.012;                         // per hand and frame
constexpr double kHandJitterCorrelation = 0.6;
constexpr double kRestClearance = 0.012;  // m, joint centres of a hand resting on the table sit this high

Side Other(Side s) {
  return s == Side::kLeft ? Side::kRight : Side::kLeft;
}
int Index(Side s) {
  return static_cast<int>(s);
}

// What one hand does in a trial.
struct HandTask {
  Side side;
  const PlacedObject* target;
  ReachPlan plan;  // onset still to be set
};

struct HandState {
  Eigen::Vector3d rest_wrist;
  HandFrame rest_frame;
  bool moves = false;
  ReachPlan plan;
};

ObjectKind TargetKind(const std::string& motion) {
  if (motion == "pick_bottle") return ObjectKind::kBottle;
  if (motion == "move_paper") return ObjectKind::kPaper;
  if (motion == "pick_book") return ObjectKind::kBook;
  if (motion == "pick_phone") return ObjectKind::kPhone;
  if (motion == "pick_pen") return ObjectKind::kPen;
  if (motion == "pick_earphones") return ObjectKind::kEarphone;
  throw std::invalid_argument("no single target kind for motion " + motion);
}

// Height of the lowest joint of a hand pose, for resting the hand on the table.
double LowestJoint(const HandBones& bones, const HandShape& shape, const Eigen::Vector3d& wrist,
                   const HandFrame& frame, Side side) {
  double lowest = INFINITY;
  for (const auto& j : PoseHand(bones, shape, wrist, frame, side)) lowest = std::min(lowest, j.z());
  return lowest;
}

Eigen::Vector2d Xy(const Eigen::Vector3d& p) {
  return p.head<2>();
}

// The reach of `side` from rest to `target`, timed for the subject's speed.
ReachPlan PlanReach(const Subject& subject, Side side, const HandState& hand, const PlacedObject& target,
                    Rng& rng) {
  ReachPlan plan;
  plan.start_wrist = hand.rest_wrist;
  plan.start_frame = hand.rest_frame;
  plan.start_shape = RestShape();
  Eigen::Vector3d approach = target.grasp_point - hand.rest_wrist;
  approach.z() = 0.0;
  approach.normalize();
  plan.end_frame = GraspFrame(target.grasp, approach, side, rng);
  plan.end_shape = GraspShape(target.grasp, target.grasp_width, subject.bones);
  const auto at_origin =
      PoseHand(subject.bones, plan.end_shape, Eigen::Vector3d::Zero(), plan.end_frame, side);
  plan.end_wrist = target.grasp_point - GraspCentre(target.grasp, at_origin);
  plan.widest_shape =
      target.grasp == GraspType::kB
          ? plan.end_shape
          : MaxApertureShape(0.8 * target.grasp_width + rng.Uniform(0.055, 0.07), subject.bones);
  plan.widest_at = rng.Uniform(0.6, 0.7);
  const Habits& h = subject.habits;
  plan.skew = rng.Uniform(h.skew_min, h.skew_max);
  plan.lift =
      h.lift_scale * (target.grasp == GraspType::kD ? rng.Uniform(0.06, 0.1) : rng.Uniform(0.03, 0.07));
  const double bow = rng.Normal(0.0, 1.0);
  plan.sideways = h.bow_is_scale ? h.path_bow * bow : std::copysign(h.path_bow + 0.01 * std::abs(bow), bow);
  plan.duration = 1.0;
  const double wanted_speed = subject.peak_speed * rng.Uniform(0.88, 1.12);
  plan.duration = std::clamp(plan.PeakSpeed() / wanted_speed, kMinReachDuration, kMaxReachDuration);
  return plan;
}

// The hand tracker's view of the true joints: correlated whole-hand jitter plus per-joint noise, depth
// (here, roughly the vertical) noisier than the image plane.
class TrackerNoise {
 public:
  TrackerNoise(const Subject& subject, Rng& rng) : subject_(subject), rng_(rng) {}

  void Apply(Side side, Frame* frame) {
    Eigen::Vector3d& drift = drift_[Index(side)];
    const double innovation =
        subject_.hand_jitter * std::sqrt(1.0 - kHandJitterCorrelation * kHandJitterCorrelation);
    for (int k = 0; k < 3; ++k) drift[k] = kHandJitterCorrelation * drift[k] + rng_.Normal(0.0, innovation);
    for (int j = 0; j < kJointsPerHand; ++j) {
      const Eigen::Vector3d noise(rng_.Normal(0.0, subject_.joint_jitter),
                                  rng_.Normal(0.0, subject_.joint_jitter),
                                  rng_.Normal(0.0, 1.5 * subject_.joint_jitter));
      frame->SetJoint(side, j, frame->Joint(side, j) + drift + noise);
    }
  }

  // Whether the tracker loses the hand in this frame (MediaPipe drops a few frames at a time).
  bool Lost(Side side) {
    int& left = dropout_left_[Index(side)];
    if (left == 0 && rng_.Chance(kDropoutStartChance)) left = rng_.Int(1, 4);
    if (left == 0) return false;
    --left;
    return true;
  }

 private:
  const Subject& subject_;
  Rng& rng_;
  Eigen::Vector3d drift_[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  int dropout_left_[2] = {0, 0};
};

}  // namespace

Trial GenerateTrial(const Subject& subject, int subject_index, const std::string& motion, int repetition,
                    const SynthOptions& options) {
  const auto motion_it = std::find(kMotions.begin(), kMotions.end(), motion);
  if (motion_it == kMotions.end()) throw std::invalid_argument("unknown motion " + motion);
  const auto motion_index = static_cast<uint64_t>(motion_it - kMotions.begin());
  Rng rng = Rng::Stream(options.seed, static_cast<uint64_t>(subject_index), motion_index * 64 + repetition);

  const Side dominant = subject.dominant, other = Other(subject.dominant);
  HandState hands[2];
  for (Side side : {Side::kLeft, Side::kRight}) {
    const double lateral = side == Side::kLeft ? -1.0 : 1.0;
    HandState& hand = hands[Index(side)];
    hand.rest_frame = RestFrame(side, rng.Uniform(0.15, 0.4));
    hand.rest_wrist = {lateral * rng.Uniform(0.16, 0.24), rng.Uniform(0.03, 0.09), 0.0};
    hand.rest_wrist.z() =
        kRestClearance - LowestJoint(subject.bones, RestShape(), hand.rest_wrist, hand.rest_frame, side);
    if (subject.style == Style::kVaried) {  // behind the table edge, held above it
      hand.rest_wrist.y() -= subject.habits.rest_back * rng.Uniform(0.5, 1.0);
      hand.rest_wrist.z() += subject.habits.rest_raise * rng.Uniform(0.5, 1.0);
    }
  }
  auto rest_xy = [&](Side s) { return Xy(hands[Index(s)].rest_wrist); };

  // Targets first, then distractors of other kinds around them.
  TableArea area;
  if (subject.style == Style::kVaried) {  // the table and its objects placed elsewhere relative to the body
    const double dx = rng.Uniform(-1.0, 1.0) * subject.habits.table_shift,
                 dy = rng.Uniform(0.0, 1.0) * subject.habits.table_shift;
    area.x_min += dx, area.x_max += dx, area.y_min += dy, area.y_max += dy;
  }
  std::vector<PlacedObject> placed;
  std::vector<HandTask> tasks;
  auto place = [&](ObjectKind kind, const Eigen::Vector2d& near, double min_d,
                   double max_d) -> const PlacedObject* {
    PlacedObject p;
    if (!PlaceRandomly(kind, static_cast<int>(placed.size()), area, placed, near, min_d, max_d, rng, &p))
      return nullptr;
    placed.push_back(p);
    return &placed.back();
  };
  // A target whose reach, timed by the subject's speed, stays in the reach ranges; re-placed until it does.
  auto place_target = [&](ObjectKind kind, Side side, double min_d, double max_d) {
    constexpr int kAttempts = 50;
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
      const PlacedObject* target = place(kind, rest_xy(side), min_d, max_d);
      if (!target) break;
      ReachPlan plan = PlanReach(subject, side, hands[Index(side)], *target, rng);
      const double peak = plan.PeakSpeed();
      if (peak >= kMinPeakSpeed && peak <= kMaxPeakSpeed) {
        tasks.push_back({side, target, plan});
        return;
      }
      placed.pop_back();
    }
    throw std::logic_error(std::string("no reachable place for the ") + Label(kind));
  };
  placed.reserve(kMaxObjects);
  std::vector<ObjectKind> target_kinds;
  if (motion == "write_on_paper") {
    const double toward_other = other == Side::kLeft ? -1.0 : 1.0;
    for (int attempt = 0; tasks.empty(); ++attempt) {
      if (attempt == 50) throw std::logic_error("no reachable place for the paper");
      PlacedObject paper =
          MakeObject(ObjectKind::kPaper, 0, {toward_other * rng.Uniform(0.0, 0.1), rng.Uniform(0.33, 0.42)},
                     rng.Uniform(-0.3, 0.3));
      // The paper hand rests on the paper's half nearest it.
      paper.grasp_point.x() += toward_other * rng.Uniform(0.03, 0.06);
      paper.grasp_point.y() -= rng.Uniform(0.02, 0.06);
      ReachPlan plan = PlanReach(subject, other, hands[Index(other)], paper, rng);
      const double peak = plan.PeakSpeed();
      if (peak < kMinPeakSpeed || peak > kMaxPeakSpeed) continue;
      placed.push_back(paper);
      tasks.push_back({other, &placed.back(), plan});
    }
    place_target(ObjectKind::kPen, dominant, 0.22, 0.5);
    target_kinds = {ObjectKind::kPaper, ObjectKind::kPen};
  } else if (motion == "pick_earphones" && rng.Chance(0.4)) {
    for (Side side : {other, dominant}) place_target(ObjectKind::kEarphone, side, 0.22, 0.5);
    target_kinds = {ObjectKind::kEarphone};
  } else {
    const ObjectKind kind = TargetKind(motion);
    place_target(kind, dominant, 0.22, 0.6);
    target_kinds = {kind};
  }
  std::vector<ObjectKind> distractor_kinds;
  for (ObjectKind k : {ObjectKind::kBottle, ObjectKind::kPaper, ObjectKind::kBook, ObjectKind::kPhone,
                       ObjectKind::kPen, ObjectKind::kEarphone})
    if (std::find(target_kinds.begin(), target_kinds.end(), k) == target_kinds.end())
      distractor_kinds.push_back(k);
  const int distractors = rng.Int(2, 4);
  for (int d = 0; d < distractors && placed.size() < static_cast<size_t>(kMaxObjects); ++d) {
    const ObjectKind kind = distractor_kinds[rng.Int(0, static_cast<int>(distractor_kinds.size()) - 1)];
    place(kind, {0.0, 0.3}, 0.0, 10.0);  // a full table simply gets fewer distractors
  }

  // Gaze: a look around the table, then (sometimes) a glance at a distractor, then the target(s). The
  // dominant hand's target is fixated last and held; each hand moves only once its target has been seen.
  std::vector<Fixation> scan;
  double t = 0.0;
  scan.push_back({t, {rng.Uniform(-0.3, 0.3), rng.Uniform(0.25, 0.55), 0.0}});
  t += rng.Uniform(0.25, 0.6);
  if (placed.size() > tasks.size() && rng.Chance(subject.habits.distractor_glance_chance)) {
    const auto& d = placed[rng.Int(static_cast<int>(tasks.size()), static_cast<int>(placed.size()) - 1)];
    scan.push_back({t, d.object.Centre()});
    t += rng.Uniform(0.15, 0.3);
  }
  double first_target_seen = t;
  for (size_t k = 0; k < tasks.size(); ++k) {
    if (k + 1 < tasks.size()) {
      scan.push_back({t, tasks[k].target->grasp_point});
      t += rng.Uniform(0.2, 0.35);
    }
  }
  const double settle = t + kSaccadeDuration;
  scan.push_back({t, tasks.back().target->grasp_point});

  HandState& lead = hands[Index(tasks.back().side)];
  lead.moves = true;
  lead.plan = tasks.back().plan;
  lead.plan.onset = settle + subject.eye_hand_latency * rng.Uniform(0.8, 1.2);
  if (subject.style == Style::kVaried && tasks.size() == 1 && rng.Chance(subject.habits.late_gaze_chance))
    lead.plan.onset = std::max(0.3, settle - rng.Uniform(0.0, 0.3));  // the hand sets off before gaze arrives
  double contact_time = lead.plan.onset + lead.plan.duration;
  if (tasks.size() == 2) {  // bimanual: the hands aim to arrive together
    HandState& second = hands[Index(tasks.front().side)];
    second.moves = true;
    second.plan = tasks.front().plan;
    second.plan.onset =
        std::max(contact_time - second.plan.duration, first_target_seen + kSaccadeDuration + 0.2);
    contact_time = std::max(contact_time, second.plan.onset + second.plan.duration);
  }
  const double end_time = contact_time + rng.Uniform(0.25, 0.45);

  Trial trial;
  trial.subject = subject.id;
  trial.motion = motion;
  trial.hands = tasks.size() == 2
                    ? HandsUsed::kBoth
                    : (tasks.front().side == Side::kLeft ? HandsUsed::kLeft : HandsUsed::kRight);
  trial.frame_rate = options.frame_rate;
  trial.source = std::string("synthetic/") + ToString(subject.style);
  const int frame_count = static_cast<int>(std::floor(end_time * options.frame_rate)) + 1;
  trial.contact_frame =
      std::min(frame_count - 1, static_cast<int>(std::ceil(contact_time * options.frame_rate)));

  // Object ids are shuffled so that the target's id says nothing.
  std::vector<int> ids(placed.size());
  for (size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
  for (size_t i = ids.size(); i > 1; --i) std::swap(ids[i - 1], ids[rng.Int(0, static_cast<int>(i) - 1)]);
  for (size_t i = 0; i < placed.size(); ++i) {
    placed[i].object.id = ids[i];
    trial.objects.push_back(placed[i].object);
  }
  if (tasks.size() == 2) {  // bimanual targets are listed left hand first
    const HandTask& left_task = tasks[0].side == Side::kLeft ? tasks[0] : tasks[1];
    const HandTask& right_task = tasks[0].side == Side::kLeft ? tasks[1] : tasks[0];
    trial.target_ids = {left_task.target->object.id, right_task.target->object.id};
  } else {
    trial.target_ids = {tasks.front().target->object.id};
  }

  TrackerNoise noise(subject, rng);
  const double rest_sway_phase = rng.Uniform(0.0, 2.0 * M_PI);
  trial.frames.resize(frame_count);
  for (int i = 0; i < frame_count; ++i) {
    Frame& frame = trial.frames[i];
    frame.t = i / options.frame_rate;
    for (Side side : {Side::kLeft, Side::kRight}) {
      const HandState& hand = hands[Index(side)];
      std::array<Eigen::Vector3d, kJointsPerHand> joints;
      if (hand.moves) {
        joints = PoseHand(subject.bones, hand.plan.Shape(frame.t), hand.plan.Wrist(frame.t),
                          hand.plan.Frame(frame.t), side);
      } else {
        const Eigen::Vector3d sway(0.002 * std::sin(1.3 * frame.t + rest_sway_phase),
                                   0.002 * std::cos(0.9 * frame.t + rest_sway_phase), 0.0);
        joints = PoseHand(subject.bones, RestShape(), hand.rest_wrist + sway, hand.rest_frame, side);
      }
      for (int j = 0; j < kJointsPerHand; ++j) frame.SetJoint(side, j, joints[j]);
      noise.Apply(side, &frame);
      frame.tracked[Index(side)] = !noise.Lost(side);
      if (!frame.tracked[Index(side)]) frame.joints.segment<kHandDims>(Index(side) * kHandDims).setZero();
    }
  }
  RenderGaze(scan, subject, rng, &trial.frames);
  return trial;
}

Style StyleOf(int subject_index, const SynthOptions& options) {
  if (options.styles == "reference") return Style::kReference;
  if (options.styles == "varied") return Style::kVaried;
  if (options.styles == "mixed") return subject_index % 2 == 0 ? Style::kReference : Style::kVaried;
  throw std::invalid_argument("unknown synthetic styles '" + options.styles +
                              "' (reference, varied or mixed)");
}

std::vector<Trial> GenerateSubject(int subject_index, const SynthOptions& options) {
  const Subject subject = MakeSubject(subject_index, options.seed, StyleOf(subject_index, options));
  std::vector<Trial> trials;
  for (const auto& motion : kMotions) {
    const int repetitions = motion == "write_on_paper" ? 1 : options.grasps_per_object;
    for (int r = 0; r < repetitions; ++r)
      trials.push_back(GenerateTrial(subject, subject_index, motion, r, options));
  }
  return trials;
}

}  // namespace gazecast::synth
