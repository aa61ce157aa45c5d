#include <gtest/gtest.h>

#include <cmath>

#include "aria_test_util.hpp"
#include "gazecast/data/aria/eye_gaze.hpp"

namespace gazecast::aria {
namespace {

using test::DataRows;
using test::Fixture;

TEST(AriaEyeGaze, EveryLayoutParsesEveryRow) {
  struct Case {
    const char* file;
    EyeGazeLayout layout;
    size_t rows;
  };
  for (const Case& c :
       {Case{"gen1/eye_gaze/generalized_eye_gaze.csv", EyeGazeLayout::kGen1Combined, 123},
        Case{"gen1/eye_gaze_vergence/generalized_gaze.csv", EyeGazeLayout::kGen1Vergence, 123},
        Case{"gen2/eye_gaze/general_eye_gaze.csv", EyeGazeLayout::kGen2, 5},
        Case{"gen2/eye_gaze/personalized_eye_gaze.csv", EyeGazeLayout::kGen2, 5}}) {
    SCOPED_TRACE(c.file);
    const EyeGazeData data = ReadEyeGaze(Fixture(c.file), BadRowPolicy::kFail);
    EXPECT_EQ(data.layout, c.layout);
    EXPECT_EQ(data.samples.size(), c.rows);
    EXPECT_EQ(data.samples.size(), DataRows(Fixture(c.file)));
    EXPECT_TRUE(data.report.skipped_rows.empty());
  }
}

TEST(AriaEyeGaze, FieldsLandWhereTheHeaderSays) {
  const EyeGazeData combined =
      ReadEyeGaze(Fixture("gen1/eye_gaze/generalized_eye_gaze.csv"), BadRowPolicy::kFail);
  EXPECT_EQ(combined.samples[0].timestamp_us, 148502622);
  EXPECT_DOUBLE_EQ(combined.samples[0].yaw_rad, 0.894797);
  EXPECT_DOUBLE_EQ(combined.samples[0].pitch_rad, 0.039713);
  EXPECT_FALSE(combined.samples[0].depth_m.has_value());  // the pre-2024 model writes no depth

  const EyeGazeData vergence =
      ReadEyeGaze(Fixture("gen1/eye_gaze_vergence/generalized_gaze.csv"), BadRowPolicy::kFail);
  const EyeGazeSample& v = vergence.samples[0];
  EXPECT_DOUBLE_EQ(v.left_yaw_rad, 0.801510214805603);
  EXPECT_DOUBLE_EQ(v.right_yaw_rad, 0.7736955881118774);
  EXPECT_DOUBLE_EQ(v.pitch_rad, -0.020560525357723236);
  EXPECT_DOUBLE_EQ(*v.depth_m, 1.598123690675182);
  ASSERT_TRUE(v.eyes.has_value());
  EXPECT_DOUBLE_EQ(v.eyes->left_cpf.x(), 0.0315);
  EXPECT_DOUBLE_EQ(v.eyes->right_cpf.x(), -0.0315);

  const EyeGazeData gen2 = ReadEyeGaze(Fixture("gen2/eye_gaze/general_eye_gaze.csv"), BadRowPolicy::kFail);
  EXPECT_DOUBLE_EQ(gen2.samples[0].yaw_rad, 0.07778378224032466);
  EXPECT_DOUBLE_EQ(gen2.samples[0].left_pitch_rad, -0.3649531942118841);
  EXPECT_DOUBLE_EQ(gen2.samples[0].right_yaw_rad, 0.13680238223075866);
  EXPECT_FALSE(gen2.samples[0].depth_m.has_value());
}

TEST(AriaEyeGaze, UnknownHeaderIsRejected) {
  EXPECT_THROW(
      ParseEyeGaze(CsvTable::FromText("tracking_timestamp_us,foo\n1,2\n", "x.csv"), BadRowPolicy::kFail),
      CsvError);
}

// projectaria_tools' own test value for getEyeGazePointAtDepth.
TEST(AriaEyeGaze, GazePointMatchesProjectAriaToolsKnownValue) {
  const Eigen::Vector3d p = GazePointAtDepthCpf(-0.102910490016660, -0.288851886987686, 1.179526637404006);
  EXPECT_NEAR(p.x(), -0.116201, 1e-5);
  EXPECT_NEAR(p.y(), -0.334356, 1e-5);
  EXPECT_NEAR(p.z(), 1.125161, 1e-5);
  EXPECT_NEAR(p.norm(), 1.179526637404006, 1e-12);
}

// projectaria_tools intersects the two eye rays (origins x = ±IPD/2 with IPD 0.063 m) in the x-z plane and
// takes atan(x / z) of the intersection as the combined yaw.
TEST(AriaEyeGaze, VergenceCombinedYawEqualsRayIntersection) {
  const EyeGazeData data =
      ReadEyeGaze(Fixture("gen1/eye_gaze_vergence/generalized_gaze.csv"), BadRowPolicy::kFail);
  for (const EyeGazeSample& s : data.samples) {
    const double tan_left = std::tan(s.left_yaw_rad), tan_right = std::tan(s.right_yaw_rad);
    const double ipd = 0.063;
    const double x = 0.5 * ipd * (tan_left + tan_right) / (tan_right - tan_left);
    const double z = ipd / (tan_right - tan_left);
    EXPECT_NEAR(s.yaw_rad, std::atan(x / z), 1e-9);
    bool fallback = true;
    const Eigen::Vector3d p = GazePointCpf(s, data.layout, 1.0, &fallback);
    EXPECT_FALSE(fallback);
    EXPECT_NEAR(p.norm(), *s.depth_m, 1e-9);
  }
}

TEST(AriaEyeGaze, CombinedLayoutWithoutDepthUsesTheFallbackDepth) {
  const EyeGazeData data =
      ReadEyeGaze(Fixture("gen1/eye_gaze/generalized_eye_gaze.csv"), BadRowPolicy::kFail);
  bool fallback = false;
  const Eigen::Vector3d p = GazePointCpf(data.samples[0], data.layout, 0.75, &fallback);
  EXPECT_TRUE(fallback);
  EXPECT_NEAR(p.norm(), 0.75, 1e-12);
  EXPECT_NEAR((p.normalized() - GazeDirectionCpf(0.894797, 0.039713)).norm(), 0.0, 1e-12);
}

TEST(AriaEyeGaze, Gen2RaysTriangulateToTheFixation) {
  EyeOrigins eyes;
  eyes.left_cpf = {0.0325, 0.0, 0.0};
  eyes.right_cpf = {-0.0325, 0.0, 0.0};
  const Eigen::Vector3d fixation(0.05, -0.12, 0.55);
  auto angles = [&](const Eigen::Vector3d& origin, double* yaw, double* pitch) {
    const Eigen::Vector3d d = (fixation - origin).normalized();
    *yaw = std::atan2(d.x(), d.z());
    *pitch = std::asin(d.y());
  };
  EyeGazeSample s;
  angles(eyes.left_cpf, &s.left_yaw_rad, &s.left_pitch_rad);
  angles(eyes.right_cpf, &s.right_yaw_rad, &s.right_pitch_rad);
  s.eyes = eyes;
  bool fallback = true;
  EXPECT_NEAR((GazePointCpf(s, EyeGazeLayout::kGen2, 1.0, &fallback) - fixation).norm(), 0.0, 1e-9);
  EXPECT_FALSE(fallback);

  // Parallel rays do not verge: the point falls back to the combined direction at the default depth.
  s.left_yaw_rad = s.right_yaw_rad = 0.1;
  s.left_pitch_rad = s.right_pitch_rad = 0.0;
  s.yaw_rad = 0.1;
  s.pitch_rad = 0.0;
  EXPECT_FALSE(TriangulateEyeRays(eyes, 0.1, 0.0, 0.1, 0.0).converges);
  const Eigen::Vector3d p = GazePointCpf(s, EyeGazeLayout::kGen2, 1.0, &fallback);
  EXPECT_TRUE(fallback);
  EXPECT_NEAR(p.norm(), 1.0, 1e-12);
}

TEST(AriaEyeGaze, Gen2FixtureRowsVergeAtArmsLength) {
  const EyeGazeData data = ReadEyeGaze(Fixture("gen2/eye_gaze/general_eye_gaze.csv"), BadRowPolicy::kFail);
  for (const EyeGazeSample& s : data.samples) {
    bool fallback = true;
    const Eigen::Vector3d p = GazePointCpf(s, data.layout, 1.0, &fallback);
    EXPECT_FALSE(fallback);
    EXPECT_GT(p.z(), 0.2);
    EXPECT_LT(p.z(), 1.5);
    // The file's combined direction points at the vergence point to within a degree.
    EXPECT_GT(p.normalized().dot(GazeDirectionCpf(s.yaw_rad, s.pitch_rad)),
              std::cos(1.0 * 3.14159265358979323846 / 180.0));
  }
}

}  // namespace
}  // namespace gazecast::aria
