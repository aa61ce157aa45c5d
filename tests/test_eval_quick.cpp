// `gazecast eval --quick` end to end: the three output files exist, the JSON has every setting, fold,
// method and input length with finite numbers, the tables have the paper's rows, the PNG decodes; and the
// splits keep test subjects and held-out motions out of training; training sets run in parallel give the
// same numbers as one after another.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "gazecast/core/rng.hpp"
#include "gazecast/data/synth/generator.hpp"
#include "gazecast/eval/grasp_fit.hpp"
#include "gazecast/eval/metrics.hpp"
#include "gazecast/eval/protocol.hpp"
#include "gazecast/eval/runner.hpp"
#include "gazecast/predict/min_jerk_reach.hpp"

namespace {

std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void ExpectFinite(const nlohmann::json& j, const std::string& where) {
  if (j.is_number()) {
    EXPECT_TRUE(std::isfinite(j.get<double>())) << where;
  } else if (j.is_object()) {
    for (const auto& [k, v] : j.items()) ExpectFinite(v, where + "/" + k);
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) ExpectFinite(j[i], where + "/" + std::to_string(i));
  }
}

std::vector<gazecast::Trial> FourSubjects() {
  gazecast::synth::SynthOptions o;
  o.seed = 1, o.subjects = 4;
  std::vector<gazecast::Trial> trials;
  for (int s = 0; s < 4; ++s)
    for (auto& t : gazecast::synth::GenerateSubject(s, o)) trials.push_back(std::move(t));
  return trials;
}

}  // namespace

TEST(EvalProtocol, SplitsKeepTestSubjectsAndHeldOutMotionsOutOfTraining) {
  using namespace gazecast::eval;
  const auto trials = FourSubjects();
  const auto folds = SubjectFolds(trials, 2);
  ASSERT_EQ(folds.size(), 2u);
  EXPECT_EQ(folds[0].size(), 2u);
  for (const auto& setting : kSettings) {
    const auto splits = MakeSplits(setting, trials, folds, kHeldOutMotions, 0);
    // LOSO: an in-style and an out-of-style split per source (the four subjects are of two styles).
    ASSERT_EQ(splits.size(), setting == "CM" ? 1u : setting == "LOSO" ? 4u : 2u) << setting;
    for (const auto& s : splits) {
      EXPECT_NO_THROW(CheckNoLeak(s, kHeldOutMotions));
      EXPECT_FALSE(s.train.empty());
      for (const auto& g : s.tests) EXPECT_FALSE(g.trials.empty()) << setting;
    }
  }
  for (const auto& s : MakeSplits("LOSO", trials, folds, kHeldOutMotions, 0)) {
    std::set<std::string> test_sources;
    for (const auto& t : s.tests[0].trials) test_sources.insert(t.source);
    ASSERT_EQ(test_sources.size(), 1u);
    for (const auto& t : s.train)
      EXPECT_EQ(t.source == *test_sources.begin(), s.setting == "LOSO-in") << s.setting << " " << t.source;
  }
  auto cs = MakeSplits("CS", trials, folds, kHeldOutMotions, 1);
  cs[0].train.push_back(cs[0].tests[0].trials[0]);  // a test subject's trial in training
  EXPECT_THROW(CheckNoLeak(cs[0], kHeldOutMotions), std::logic_error);
  auto cm = MakeSplits("CM", trials, folds, kHeldOutMotions, 0);
  cm[0].train.push_back(cm[0].tests[0].trials[0]);  // a held-out motion in training
  EXPECT_THROW(CheckNoLeak(cm[0], kHeldOutMotions), std::logic_error);
}

// A split trains and tests at one frame rate: a test trial at another is refused with both rates named
// before anything trains.
TEST(EvalProtocol, ATestTrialAtAnotherFrameRateIsRefused) {
  using namespace gazecast::eval;
  auto trials = FourSubjects();
  const auto folds = SubjectFolds(trials, 2);
  const std::string test_subject = folds[0][0];
  for (auto& t : trials)
    if (t.subject == test_subject) t.frame_rate = 60.0;
  const auto splits = MakeSplits("CS", trials, folds, kHeldOutMotions, 1);
  ASSERT_EQ(splits.size(), 1u);
  try {
    RunSplit(splits[0], RunConfig{});
    ADD_FAILURE() << "a 60 Hz test trial was measured beside 30 Hz training trials";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find("test trial " + test_subject), 0u) << what;
    EXPECT_NE(what.find("60.0"), std::string::npos) << what;
    EXPECT_NE(what.find("30.0"), std::string::npos) << what;
  }
}

TEST(EvalMetrics, ScoreHoldsTheLastFrameAndTheReachEndsAtTheGazedObject) {
  using namespace gazecast;
  const auto trials = FourSubjects();
  const std::vector<Trial> one = {trials[0]};
  const auto test = eval::PrepareTestTrials(one, OnsetConfig{});
  ASSERT_EQ(test.size(), 1u);
  const auto& t = test[0];
  // A perfect forecast scores zero; a one-frame forecast of the end pose holds it over the horizon.
  const int first = eval::FirstFutureFrame(t, 8, 24);
  std::vector<Pose> exact;
  for (int k = first; k <= t.trial->contact_frame; ++k) exact.push_back(t.truth[std::max(0, k)].joints);
  const auto e = eval::ScoreForecast(t, first, exact);
  EXPECT_NEAR(e.end_pose, 0, 1e-12);
  EXPECT_NEAR(e.average, 0, 1e-12);
  const std::vector<Pose> single = {exact.back()};  // held: end pose exact, average not
  const auto held = eval::ScoreForecast(t, first, single);
  EXPECT_NEAR(held.end_pose, 0, 1e-12);
  EXPECT_GT(held.average, 0);

  // Minimum-jerk reach: the moving palm ends at the centre of the object nearest the last gaze point.
  PredictorInput input;
  input.objects = t.trial->objects;
  for (int i = 0; i < 10; ++i) input.frames.push_back(t.trial->frames[t.trial->contact_frame - 10 + i]);
  const Forecast f = MinJerkReachPredictor().Predict(input);
  ASSERT_FALSE(f.frames.empty());
  Eigen::Vector3d gaze = Eigen::Vector3d::Zero();
  for (const auto& fr : input.frames)
    if (fr.gaze_valid) gaze = fr.gaze;
  const SceneObject* nearest = nullptr;
  double d = INFINITY;
  for (const auto& o : input.objects)
    if (o.DistanceTo(gaze) < d) d = o.DistanceTo(gaze), nearest = &o;
  ASSERT_NE(nearest, nullptr);
  EXPECT_LT((PalmPosition(f.frames.back(), f.moving_hand) - nearest->Centre()).norm(), 1e-9);
}

// Reaches of either hand whose palms stop at a planted place relative to their objects, seen from wherever
// the reach comes: the fit reads each label's offset back in the reach's frame, the median shrugging off a
// few grasps that went elsewhere; a label with too few reaches is left to its shape's and every object's.
TEST(EvalQuick, GraspOffsetsAreReadBackFromWhereThePalmsStop) {
  using namespace gazecast;
  const std::map<std::string, GraspOffset> planted = {{"book", {-0.09, 0.05, 0.06}},
                                                      {"pen", {0.02, -0.03, 0.08}}};
  Rng rng(11);
  std::vector<Trial> trials;
  for (int i = 0; i < 50; ++i) {
    const std::string label = i < 22 ? "book" : i < 44 ? "pen" : "cup";
    const bool odd = i % 11 == 5;  // a grasp that stopped 20 cm away
    Trial t;
    t.subject = i < 25 ? "S01" : "S02", t.motion = "pick_" + label, t.contact_frame = 40;
    const Eigen::Vector3d centre(rng.Uniform(-0.5, 0.5), rng.Uniform(0.2, 0.6), 0.8);
    SceneObject o{1, label, {centre}};
    if (label == "book")
      o.keypoints = {centre + Eigen::Vector3d(-0.1, -0.1, 0), centre + Eigen::Vector3d(0.1, -0.1, 0),
                     centre + Eigen::Vector3d(0.1, 0.1, 0), centre + Eigen::Vector3d(-0.1, 0.1, 0)};
    if (label == "pen")
      o.keypoints = {centre - Eigen::Vector3d(0.05, 0, 0), centre + Eigen::Vector3d(0.05, 0, 0)};
    t.objects = {o};
    t.target_ids = {1};
    const Side hand = i % 2 == 0 ? Side::kLeft : Side::kRight;
    t.hands = hand == Side::kLeft ? HandsUsed::kLeft : HandsUsed::kRight;
    const double heading = rng.Uniform(-M_PI, M_PI);
    const Eigen::Vector3d from =
        centre + 0.4 * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0) + Eigen::Vector3d(0, 0, 0.1);
    const GraspOffset offset = planted.count(label) ? planted.at(label) : GraspOffset(0, 0, 0.03);
    const Eigen::Vector3d rest = centre + ReachAxes(from, centre, hand) * offset +
                                 (odd ? Eigen::Vector3d(0.2, 0, 0) : Eigen::Vector3d::Zero());
    for (int k = 0; k < 60; ++k) {
      const double u = std::clamp((k - 15) / 25.0, 0.0, 1.0);
      Frame f;
      f.t = k / 30.0;
      f.tracked[0] = f.tracked[1] = true;
      f.gaze_valid = true, f.gaze = centre;
      for (int j = 0; j < kJointsPerHand; ++j) {
        f.SetJoint(hand == Side::kLeft ? Side::kRight : Side::kLeft, j, Eigen::Vector3d(-0.6, -0.2, 0.9));
        f.SetJoint(hand, j, from + u * u * u * (10 - 15 * u + 6 * u * u) * (rest - from));
      }
      t.frames.push_back(f);
    }
    trials.push_back(std::move(t));
  }
  const std::vector<eval::TestTrial> test = eval::PrepareTestTrials(trials, OnsetConfig{});
  ASSERT_EQ(test.size(), trials.size());
  const GraspOffsets fitted = eval::FitGraspOffsets(test, {}, /*min_samples=*/20);
  ASSERT_EQ(fitted.by_label.size(), 2u);  // 6 cups are too few
  for (const auto& [label, offset] : planted)
    EXPECT_LT((fitted.by_label.at(label) - offset).norm(), 0.002)
        << label << ": " << fitted.by_label.at(label);
  EXPECT_EQ(fitted.by_shape.count(1), 0u);  // the cups' shape: too few too
  ASSERT_TRUE(fitted.overall.has_value());
  const SceneObject cup{1, "cup", {Eigen::Vector3d::Zero()}};
  EXPECT_EQ(fitted.For(cup), *fitted.overall);
  // As if books had never been seen: neither their label nor their shape (only books have four key points).
  const GraspOffsets without_books = eval::FitGraspOffsets(test, {"book", ""}, /*min_samples=*/20);
  EXPECT_EQ(without_books.by_label.count("book"), 0u);
  EXPECT_EQ(without_books.by_label.count("pen"), 1u);
  EXPECT_EQ(without_books.by_shape.count(4), 0u);
  // As if S01 had never been seen: every book is theirs, 19 of the pens are S02's.
  const GraspOffsets without_s01 = eval::FitGraspOffsets(test, {"", "S01"}, /*min_samples=*/10);
  EXPECT_EQ(without_s01.by_label.count("book"), 0u);
  EXPECT_EQ(without_s01.by_label.count("pen"), 1u);
}

TEST(EvalQuick, RunsEndToEndAndWritesFiniteResults) {
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / ("gazecast_eval_quick_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string command = std::string(GAZECAST_BIN_DIR) + "/gazecast eval --quick --out " + out.string() +
                              " > " + (out.string() + ".log") + " 2>&1";
  const int rc = std::system(command.c_str());
  const std::string log = ReadFile(out.string() + ".log");
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("ETA"), std::string::npos) << log;
  EXPECT_NE(log.find("training generator 'none'"), std::string::npos) << log;

  const auto j = nlohmann::json::parse(ReadFile(out / "results.json"));
  ExpectFinite(j, "results.json");
  const std::vector<std::string> methods = {
      "linear", "conv", "sum", "none", "served", "constant_velocity", "min_jerk_reach", "vqvae_floor"};
  const std::vector<int> frames = j.at("run").at("input_frames").get<std::vector<int>>();
  ASSERT_FALSE(frames.empty());
  for (const char* setting : {"CS", "CM", "CSM"}) {
    const auto& s = j.at("settings").at(setting);
    ASSERT_EQ(s.at("folds").size(), 2u) << setting;  // 2 folds (CM: 2 test groups of one training set)
    for (const auto& fold : s.at("folds")) {
      EXPECT_GT(fold.at("train_trials").get<int>(), 0);
      EXPECT_GT(fold.at("test_trials").get<int>(), 0);
      for (const auto& m : methods)
        for (int n : frames) {
          const auto& e = fold.at("methods").at(m).at(std::to_string(n));
          EXPECT_GE(e.at("end_pose_error_m").get<double>(), 0) << setting << " " << m << " " << n;
          EXPECT_GE(e.at("average_error_m").get<double>(), 0);
          const double target = e.at("target_correct_fraction").get<double>();
          EXPECT_TRUE(target >= 0 && target <= 1) << setting << " " << m << " " << n;
        }
    }
    for (const auto& m : methods)
      for (int n : frames) {
        const auto& spread = s.at("summary").at(m).at("end_pose_error_m").at(std::to_string(n));
        EXPECT_GT(spread.at("folds").get<int>(), 0) << setting << " " << m << " " << n;
        EXPECT_GE(spread.at("std").get<double>(), 0);
        EXPECT_TRUE(s.at("summary").at(m).at("average_error_m").contains(std::to_string(n)));
        EXPECT_TRUE(s.at("summary").at(m).at("target_correct_fraction").contains(std::to_string(n)));
      }
    EXPECT_TRUE(j.at("claims").at(setting).contains("gaze_vs_no_gaze_end_pose")) << setting;
  }
  // CM trains on every subject, CS and CSM never on a test subject.
  for (const char* setting : {"CS", "CSM"})
    for (const auto& fold : j["settings"][setting]["folds"])
      for (const auto& s : fold["test_subjects"])
        for (const auto& tr : fold["train_subjects"]) EXPECT_NE(s, tr);

  const std::string md = ReadFile(out / "tables.md");
  for (const char* row :
       {"| CS |", "| CM |", "| CSM |", "Linear", "Convolution", "Summation", "No gaze", "Constant velocity",
        "Min-jerk reach", "VQ-VAE floor", "End-pose", "Average", "Target object named"})
    EXPECT_NE(md.find(row), std::string::npos) << row;
  EXPECT_EQ(md.find("nan"), std::string::npos);

  const std::string png = ReadFile(out / "figure4.png");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  fs::remove_all(out);
  fs::remove(out.string() + ".log");
}

// One extra synthetic subject (S05 after S01–S04): every split trains on it, none tests on it, and it is in
// no fold (one variant, no served fit, to keep the sanitizer build's run short).
TEST(EvalQuick, ExtraTrainingSubjectsTrainEverySplitAndAreNeverTested) {
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / ("gazecast_eval_extra_" + std::to_string(::getpid()));
  const std::string command = std::string(GAZECAST_BIN_DIR) +
                              "/gazecast eval --quick --settings CS,CM --run-folds 1 --variants none "
                              "--train-subjects 1 --out " +
                              out.string() + " > " + out.string() + ".log 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << ReadFile(out.string() + ".log");
  const auto j = nlohmann::json::parse(ReadFile(out / "results.json"));
  const auto& data = j.at("run").at("data");
  EXPECT_EQ(data.at("extra_train_subjects").get<int>(), 1);
  EXPECT_GT(data.at("extra_train_trials").get<int>(), 0);
  for (const auto& group : j.at("run").at("fold_subjects"))
    for (const auto& s : group) EXPECT_NE(s, "S05");
  for (const char* setting : {"CS", "CM"}) {
    ASSERT_FALSE(j.at("settings").at(setting).at("folds").empty()) << setting;
    for (const auto& fold : j["settings"][setting]["folds"]) {
      const auto train = fold.at("train_subjects").get<std::vector<std::string>>();
      EXPECT_NE(std::find(train.begin(), train.end(), "S05"), train.end()) << setting;
      for (const auto& s : fold.at("test_subjects")) EXPECT_NE(s, "S05") << setting;
      EXPECT_EQ(fold.at("test_subjects"), j["run"]["fold_subjects"][fold.at("fold").get<size_t>()])
          << setting;
      const auto validation = fold.at("validation_subjects").get<std::vector<std::string>>();
      EXPECT_EQ(validation, std::vector<std::string>({"S04", "S05"})) << setting;  // --quick keeps 2
    }
  }
  fs::remove_all(out);
  fs::remove(out.string() + ".log");
}

TEST(EvalQuick, ExtraTrainingSubjectsAreRefusedForLeaveOneStyleOut) {
  const std::string log =
      (std::filesystem::temp_directory_path() / ("gazecast_eval_loso_" + std::to_string(::getpid())))
          .string();
  const std::string command = std::string(GAZECAST_BIN_DIR) +
                              "/gazecast eval --quick --settings LOSO --train-subjects 1 --out " + log +
                              ".out > " + log + " 2>&1";
  EXPECT_NE(std::system(command.c_str()), 0);
  EXPECT_NE(ReadFile(log).find("--train-subjects does not apply to LOSO"), std::string::npos)
      << ReadFile(log);
  std::filesystem::remove(log);
  std::filesystem::remove_all(log + ".out");
}

TEST(EvalQuick, TrainingSetsInParallelGiveTheSameNumbers) {
  namespace fs = std::filesystem;
  auto run = [](int jobs) {
    const fs::path out = fs::temp_directory_path() /
                         ("gazecast_eval_jobs" + std::to_string(jobs) + "_" + std::to_string(::getpid()));
    const std::string command = std::string(GAZECAST_BIN_DIR) +
                                "/gazecast eval --quick --settings CS --jobs " + std::to_string(jobs) +
                                " --out " + out.string() + " > /dev/null 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    auto j = nlohmann::json::parse(ReadFile(out / "results.json"));
    fs::remove_all(out);
    return j;
  };
  const auto serial = run(1), parallel = run(2);
  EXPECT_EQ(parallel.at("run").at("jobs"), 2);
  for (const char* setting : {"CS"}) {  // two training sets, run one after the other and at once
    const auto& a = serial.at("settings").at(setting);
    const auto& b = parallel.at("settings").at(setting);
    EXPECT_EQ(a.at("summary"), b.at("summary")) << setting;
    ASSERT_EQ(a.at("folds").size(), b.at("folds").size());
    for (size_t i = 0; i < a.at("folds").size(); ++i)
      EXPECT_EQ(a.at("folds")[i].at("methods"), b.at("folds")[i].at("methods")) << setting << " " << i;
  }
}
