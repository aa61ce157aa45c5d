#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "aria_test_util.hpp"
#include "gazecast/core/trial_io.hpp"
#include "gazecast/data/aria/device_cpf.hpp"
#include "gazecast/data/aria/importer.hpp"

namespace gazecast::aria {
namespace {

using test::Fixture;
using test::ScratchDir;

constexpr int kLeft = static_cast<int>(Side::kLeft);
constexpr int kRight = static_cast<int>(Side::kRight);

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

const char* kAnnotation = R"({
  "subject": "aria01",
  "motion": "pick_bottle",
  "hands": "right",
  "objects": [
    {"id": 1, "label": "bottle", "keypoints": [[0.4, 0.1, 0.0], [0.4, 0.1, 0.2]]},
    {"id": 2, "label": "cup", "keypoints": [[0.2, -0.3, 0.0]]}
  ],
  "targets": [1],
  "contact_frame": 1
})";

TEST(AriaAnnotation, ParsesTheDocumentedFields) {
  const Annotation a = ParseAnnotation(R"({
    "subject": "s1", "motion": "write_on_paper", "hands": "both", "frame_rate": 30,
    "window_us": [100, 200],
    "objects": [{"id": 3, "label": "pen", "keypoints": [[1, 2, 3]]}, {"id": 4, "label": "paper",
                 "keypoints": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]}],
    "targets": [3, 4], "contact_time_us": 150,
    "T_device_cpf": {"translation": [0.01, 0.02, 0.03], "quaternion_xyzw": [0, 0, 0.7071067811865476, 0.7071067811865476]}
  })",
                                       "a.json");
  EXPECT_EQ(a.hands, HandsUsed::kBoth);
  EXPECT_DOUBLE_EQ(*a.frame_rate, 30.0);
  EXPECT_EQ(*a.window_start_us, 100);
  EXPECT_EQ(a.objects[1].keypoints.size(), 4u);
  EXPECT_EQ(a.target_ids, (std::vector<int>{3, 4}));
  EXPECT_EQ(*a.contact_time_us, 150);
  EXPECT_FALSE(a.contact_frame.has_value());
  ASSERT_TRUE(a.device_from_cpf.has_value());
  EXPECT_NEAR((*a.device_from_cpf * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(0.01, 1.02, 0.03)).norm(), 0.0,
              1e-12);
}

TEST(AriaAnnotation, ErrorsNameTheField) {
  auto error = [](const std::string& text) -> std::string {
    try {
      ParseAnnotation(text, "a.json");
    } catch (const AnnotationError& e) {
      return e.what();
    }
    return "";
  };
  const std::string objects = R"("objects": [{"id": 1, "label": "bottle", "keypoints": [[0, 0, 0]]}])";
  const std::string base = R"("subject": "s", "hands": "right", )" + objects;
  EXPECT_EQ(
      error("{" + base + R"(, "motion": "juggle", "targets": [1], "contact_frame": 0})"),
      "a.json: motion: 'juggle' is not one of pick_bottle, move_paper, pick_book, pick_phone, pick_pen, "
      "pick_earphones, write_on_paper");
  EXPECT_EQ(error("{" + base + R"(, "motion": "pick_pen", "targets": [7], "contact_frame": 0})"),
            "a.json: targets[0]: no object with id 7");
  EXPECT_EQ(error("{" + base + R"(, "motion": "pick_pen", "targets": [1]})"),
            "a.json: contact_time_us: give exactly one of contact_time_us and contact_frame");
  EXPECT_EQ(error(R"({"motion": "pick_pen"})"), "a.json: subject: missing field");
  EXPECT_EQ(
      error(
          "{" + base +
          R"(, "motion": "pick_pen", "targets": [1], "contact_frame": 0, "T_device_cpf": {"translation": [0, 0, 0], "quaternion_xyzw": [0, 0, 0, 2]}})"),
      "a.json: T_device_cpf.quaternion_xyzw: not a unit quaternion");
  EXPECT_NE(error("{not json"), "");
}

TEST(AriaDeviceCpf, DefaultIsARigidTransformAFewCentimetresFromTheDeviceOrigin) {
  const Eigen::Isometry3d device_from_cpf = DefaultDeviceFromCpf();
  EXPECT_NEAR(
      (device_from_cpf.linear().transpose() * device_from_cpf.linear() - Eigen::Matrix3d::Identity()).norm(),
      0.0, 1e-12);
  EXPECT_NEAR(device_from_cpf.linear().determinant(), 1.0, 1e-12);
  // The CPF origin (between the eyes) is ~7 cm from the left SLAM camera, the device frame's origin.
  EXPECT_NEAR(device_from_cpf.translation().norm(), 0.0696, 1e-3);
  // And the left SLAM camera sits at its CAD position in CPF.
  EXPECT_NEAR(
      (device_from_cpf.inverse().translation() - Eigen::Vector3d(0.069051, 0.002372, 0.009254)).norm(), 0.0,
      1e-12);
}

TEST(AriaImport, FindsTheFilesOfAnMpsFolder) {
  const AriaInputPaths paths = FindMpsFiles(Fixture("gen1"));
  EXPECT_EQ(paths.eye_gaze, Fixture("gen1/eye_gaze_vergence/generalized_gaze.csv"));
  EXPECT_EQ(paths.hand_tracking, Fixture("gen1/hand_tracking/hand_tracking_results_v2.csv"));
  EXPECT_EQ(paths.wrist_and_palm, Fixture("gen1/hand_tracking/wrist_and_palm_poses.csv"));
  EXPECT_EQ(paths.trajectory, Fixture("gen1/trajectory/closed_loop_trajectory_geo_missing.csv"));
  EXPECT_EQ(FindMpsFiles(Fixture("gen2")).eye_gaze, Fixture("gen2/eye_gaze/personalized_eye_gaze.csv"));
  EXPECT_THROW(FindMpsFiles(Fixture("no_such_folder")), ImportError);
}

// The fixture files come from different recordings: the hand samples (1762-1817 s device time) never fall
// inside the trajectory (149.2-149.4 s), so an honest import has no frame to give.
TEST(AriaImport, FixtureHandsOutsideTheTrajectoryAreAClearError) {
  ScratchDir dir("aria_import_error");
  AriaInputPaths paths = FindMpsFiles(Fixture("gen1"));
  paths.annotation = dir.Write("annotation.json", kAnnotation);
  try {
    ImportAria(paths, ImportOptions());
    FAIL() << "expected an ImportError";
  } catch (const ImportError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("hand samples span [1762.609162, 1817.200420] s"), std::string::npos) << message;
    EXPECT_NE(message.find("trajectory spans [149.202610, 149.399055] s"), std::string::npos) << message;
  }
}

// Without a trajectory the fixture imports in the device frame; its gaze (148-161 s) is nowhere near the hand
// frames, so every frame says gaze_valid = false.
TEST(AriaImport, FixtureInDeviceFrameGivesAValidTrialWithoutGaze) {
  ScratchDir dir("aria_import_device");
  AriaInputPaths paths = FindMpsFiles(Fixture("gen1"));
  paths.trajectory.clear();
  paths.annotation = dir.Write("annotation.json", kAnnotation);
  ImportOptions options;
  options.device_is_world = true;
  const ImportResult result = ImportAria(paths, options);
  const Trial& trial = result.trial;
  EXPECT_NO_THROW(ValidateTrial(trial, "import"));
  ASSERT_EQ(trial.frames.size(), 8u);
  EXPECT_NEAR(trial.frame_rate, 5.0, 1e-3);  // median spacing 200 ms
  EXPECT_EQ(result.report.frames_tracked[kLeft], 3u);
  EXPECT_EQ(result.report.frames_gaze_valid, 0u);
  EXPECT_EQ(result.report.gaze_layout, "gen1-vergence");
  EXPECT_EQ(result.report.wrist_and_palm_samples, 122u);
  EXPECT_EQ(result.report.SkippedRows(), 0u);
  for (const Frame& f : trial.frames) EXPECT_FALSE(f.gaze_valid);
  EXPECT_DOUBLE_EQ(trial.frames[1].t, 0.199972);
  EXPECT_EQ(trial.source, "aria");
  // Device frame: joint 0 of the left hand is Aria's wrist landmark as written in the file.
  EXPECT_NEAR((trial.frames[0].Joint(Side::kLeft, 0) - Eigen::Vector3d(0.187311, -0.188174, 0.247045)).norm(),
              0.0, 1e-12);
  // The right hand is untracked in frame 0 and holds its first tracked pose (frame 1).
  EXPECT_FALSE(trial.frames[0].Tracked(Side::kRight));
  EXPECT_TRUE(trial.frames[1].Tracked(Side::kRight));
  EXPECT_EQ(trial.frames[0].joints.segment<kHandDims>(kHandDims),
            trial.frames[1].joints.segment<kHandDims>(kHandDims));

  const std::string out = dir.Path("aria01_pick_bottle_00.trial.json");
  WriteTrial(trial, out);
  const Trial back = ReadTrial(out);
  EXPECT_EQ(back.frames.size(), trial.frames.size());
  EXPECT_EQ(back.contact_frame, 1);
}

// Re-stamping the fixture hand rows into the trajectory's time span (here, in the test) lets the real hand,
// gaze and trajectory rows run through the whole chain.
TEST(AriaImport, FixtureRestampedIntoTheTrajectoryImportsEndToEnd) {
  ScratchDir dir("aria_import_restamped");
  std::istringstream original(ReadText(Fixture("gen1/hand_tracking/hand_tracking_results_v2.csv")));
  std::string line, restamped;
  std::getline(original, line);
  restamped = line + "\n";
  for (int k = 0; std::getline(original, line); ++k)
    restamped += std::to_string(149210000 + 20000 * k) + line.substr(line.find(',')) + "\n";
  AriaInputPaths paths = FindMpsFiles(Fixture("gen1"));
  paths.hand_tracking = dir.Write("hand_tracking_results.csv", restamped);
  paths.annotation = dir.Write("annotation.json", kAnnotation);
  const ImportResult result = ImportAria(paths, ImportOptions());
  const Trial& trial = result.trial;
  ASSERT_EQ(trial.frames.size(), 8u);
  EXPECT_NEAR(trial.frame_rate, 50.0, 1e-9);
  EXPECT_EQ(result.report.hand_samples_outside_trajectory, 0u);
  EXPECT_EQ(result.report.gaze_samples_outside_trajectory,
            121u);  // only 149.2026 s and 149.3026 s are inside
  EXPECT_EQ(result.report.frames_gaze_valid, 8u);

  ReadReport unused;
  const auto trajectory = ClosedLoopTrajectory::Read(paths.trajectory, BadRowPolicy::kFail, &unused);
  const auto hands = ReadHandTracking(paths.hand_tracking, BadRowPolicy::kFail);
  const Eigen::Isometry3d world_from_device = *trajectory.WorldFromDevice(149210000.0);
  const Eigen::Vector3d wrist_device = hands.samples[0].hands[kLeft].landmarks_device[kAriaWrist];
  EXPECT_NEAR((trial.frames[0].Joint(Side::kLeft, 0) - world_from_device * wrist_device).norm(), 0.0, 1e-12);

  // Frame 0 (149.210 s) lies between the gaze samples at 149.202622 s and 149.302622 s.
  const auto gaze = ReadEyeGaze(paths.eye_gaze, BadRowPolicy::kFail);
  auto gaze_world = [&](size_t i) {
    bool fallback = false;
    const Eigen::Vector3d cpf = GazePointCpf(gaze.samples[i], gaze.layout, 1.0, &fallback);
    return Eigen::Vector3d(*trajectory.WorldFromDevice(gaze.samples[i].timestamp_us) *
                           (DefaultDeviceFromCpf() * cpf));
  };
  ASSERT_EQ(gaze.samples[7].timestamp_us, 149202622);
  const double alpha = (149210000.0 - 149202622.0) / 100000.0;
  EXPECT_NEAR((trial.frames[0].gaze - ((1 - alpha) * gaze_world(7) + alpha * gaze_world(8))).norm(), 0.0,
              1e-9);

  // With a frame rate in the annotation the same samples are resampled: 0.14 s at 30 Hz is 5 frames.
  std::string annotation = kAnnotation;
  annotation.insert(annotation.find('{') + 1, "\"frame_rate\": 30,");
  paths.annotation = dir.Write("annotation30.json", annotation);
  const ImportResult resampled = ImportAria(paths, ImportOptions());
  EXPECT_EQ(resampled.trial.frames.size(), 5u);
  EXPECT_DOUBLE_EQ(resampled.trial.frame_rate, 30.0);
  EXPECT_NEAR(resampled.trial.frames[4].t, 4.0 / 30.0, 1e-12);
}

// A scene small enough to work out by hand. The device stands at (1, 2, 0), turned 90 degrees about z, so a
// device point (x, y, z) is the world point (1 - y, 2 + x, z).
struct HandMadeScene {
  ScratchDir dir{"aria_import_handmade"};
  AriaInputPaths paths;

  HandMadeScene() {
    const double s = std::sqrt(0.5);
    std::ostringstream trajectory;
    trajectory
        << "graph_uid,tracking_timestamp_us,utc_timestamp_ns,tx_world_device,ty_world_device,tz_world_device,"
           "qx_world_device,qy_world_device,qz_world_device,qw_world_device\n";
    for (long t : {0L, 1000000L}) trajectory << "g," << t << ",0,1,2,0,0,0," << s << "," << s << "\n";
    paths.trajectory = dir.Write("trajectory.csv", trajectory.str());

    std::ostringstream hands;
    hands << "tracking_timestamp_us";
    for (const char* side : {"left", "right"}) {
      hands << "," << side << "_tracking_confidence";
      for (int k = 0; k < 21; ++k)
        for (char axis : {'x', 'y', 'z'})
          hands << ",t" << axis << "_" << side << "_landmark_" << k << "_device";
    }
    hands << "\n";
    for (int frame = 0; frame <= 6; ++frame) {
      hands << frame * 100000 << ",-1";
      for (int k = 0; k < 63; ++k) hands << ",0";
      hands << (frame == 3 ? ",-1" : ",0.9");  // the right hand drops out in frame 3
      for (int k = 0; k < 21; ++k) hands << "," << 0.01 * k + 0.001 * frame << ",0,0.3";
      hands << "\n";
    }
    paths.hand_tracking = dir.Write("hands.csv", hands.str());

    paths.eye_gaze =
        dir.Write("gaze.csv",
                  "tracking_timestamp_us,yaw_rads_cpf,pitch_rads_cpf,yaw_low_rads_cpf,"
                  "pitch_low_rads_cpf,yaw_high_rads_cpf,pitch_high_rads_cpf,depth_m,session_uid\n"
                  "0,0,0,0,0,0,0,0.5,u\n"
                  "500000,0,0,0,0,0,0,0.5,u\n");
    paths.annotation = dir.Write("annotation.json", R"({
      "subject": "h", "motion": "pick_phone", "hands": "right",
      "objects": [{"id": 5, "label": "phone", "keypoints": [[1, 2.3, 0]]}], "targets": [5],
      "contact_time_us": 260000,
      "T_device_cpf": {"translation": [0, 0, 0.1], "quaternion_xyzw": [0, 0, 0, 1]}
    })");
  }
};

TEST(AriaImport, HandMadeSceneLandsWhereExpected) {
  HandMadeScene scene;
  const ImportResult result = ImportAria(scene.paths, ImportOptions());
  const Trial& trial = result.trial;
  ASSERT_EQ(trial.frames.size(), 7u);
  EXPECT_NEAR(trial.frame_rate, 10.0, 1e-9);
  EXPECT_EQ(trial.contact_frame, 3);  // 0.26 s is nearest to frame 3 at 0.3 s
  // Right-hand landmark k sits at device (0.01 k + 0.001 frame, 0, 0.3).
  auto expected = [](int aria_landmark, int frame) {
    return Eigen::Vector3d(1.0, 2.0 + 0.01 * aria_landmark + 0.001 * frame, 0.3);
  };
  EXPECT_NEAR((trial.frames[2].Joint(Side::kRight, 0) - expected(kAriaWrist, 2)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((trial.frames[2].Joint(Side::kRight, 8) - expected(1, 2)).norm(), 0.0, 1e-12);
  EXPECT_TRUE(trial.frames[2].Tracked(Side::kRight));
  EXPECT_FALSE(trial.frames[3].Tracked(Side::kRight));
  EXPECT_EQ(trial.frames[3].joints, trial.frames[2].joints);  // held
  for (const Frame& f : trial.frames) EXPECT_FALSE(f.Tracked(Side::kLeft));
  // Gaze: CPF (0, 0, 0.5) -> device (0, 0, 0.6) -> world (1, 2, 0.6), sampled at 0 s and 0.5 s only: frames
  // within 0.1 s of a sample see it, frames 0.2 s and 0.3 s away do not.
  const bool expected_valid[7] = {true, true, false, false, true, true, true};
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(trial.frames[i].gaze_valid, expected_valid[i]) << "frame " << i;
    EXPECT_NEAR((trial.frames[i].gaze - Eigen::Vector3d(1.0, 2.0, 0.6)).norm(), 0.0, 1e-12);
  }
  EXPECT_EQ(result.report.frames_tracked[kRight], 6u);
  EXPECT_EQ(result.report.frames_gaze_valid, 5u);
}

TEST(AriaImport, BadRowsAreCountedOrFatal) {
  HandMadeScene scene;
  std::string hands = ReadText(scene.paths.hand_tracking);
  const size_t third_row = hands.find("200000,");
  hands.replace(third_row, 7, "2e5x,");  // line 4
  scene.paths.hand_tracking = scene.dir.Write("hands_bad.csv", hands);
  const ImportResult result = ImportAria(scene.paths, ImportOptions());
  EXPECT_EQ(result.trial.frames.size(), 6u);
  EXPECT_EQ(result.report.SkippedRows(), 1u);
  EXPECT_EQ(result.report.files[0].skipped_rows[0],
            scene.paths.hand_tracking + ":4: column tracking_timestamp_us: '2e5x' is not an integer");
  ImportOptions strict;
  strict.bad_rows = BadRowPolicy::kFail;
  EXPECT_THROW(ImportAria(scene.paths, strict), CsvError);
}

TEST(AriaImport, ContactOutsideTheFramesIsAnError) {
  HandMadeScene scene;
  std::string annotation = ReadText(scene.paths.annotation);
  annotation.replace(annotation.find("260000"), 6, "9000000");
  scene.paths.annotation = scene.dir.Write("late.json", annotation);
  EXPECT_THROW(ImportAria(scene.paths, ImportOptions()), ImportError);
}

// The command line, when the gazecast binary has been built alongside.
TEST(AriaImportCli, ImportsAnMpsFolder) {
  const std::string binary = std::string(GAZECAST_BIN_DIR) + "/gazecast";
  if (!std::ifstream(binary)) GTEST_SKIP() << binary << " not built";
  ScratchDir dir("aria_import_cli");
  const std::string annotation = dir.Write("annotation.json", kAnnotation);
  const std::string out = dir.Path("out.trial.json");
  const std::string command = binary + " import-aria --mps " + Fixture("gen1") +
                              " --device-is-world --annotation " + annotation + " --out " + out + " > " +
                              dir.Path("log.txt") + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << ReadText(dir.Path("log.txt"));
  EXPECT_EQ(ReadTrial(out).frames.size(), 8u);
  const std::string log = ReadText(dir.Path("log.txt"));
  EXPECT_NE(log.find("frames           8"), std::string::npos) << log;
  EXPECT_NE(log.find("skipped rows     0"), std::string::npos) << log;
  const std::string with_trajectory = binary + " import-aria --mps " + Fixture("gen1") + " --annotation " +
                                      annotation + " --out " + out + " > " + dir.Path("log2.txt") + " 2>&1";
  EXPECT_NE(std::system(with_trajectory.c_str()), 0);
  EXPECT_NE(ReadText(dir.Path("log2.txt")).find("are the files from the same recording?"), std::string::npos);
}

}  // namespace
}  // namespace gazecast::aria
