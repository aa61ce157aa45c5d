#include <gtest/gtest.h>

#include <set>

#include "aria_test_util.hpp"
#include "gazecast/data/aria/hand_tracking.hpp"
#include "gazecast/data/aria/wrist_and_palm_poses.hpp"

namespace gazecast::aria {
namespace {

using test::DataRows;
using test::Fixture;

constexpr int kLeft = static_cast<int>(Side::kLeft);
constexpr int kRight = static_cast<int>(Side::kRight);

TEST(AriaHandTracking, BothVersionsParseEveryRow) {
  for (const char* file : {"gen1/hand_tracking/hand_tracking_results_v1.csv",
                           "gen1/hand_tracking/hand_tracking_results_v2.csv"}) {
    SCOPED_TRACE(file);
    const HandTrackingData data = ReadHandTracking(Fixture(file), BadRowPolicy::kFail);
    EXPECT_EQ(data.samples.size(), 8u);
    EXPECT_EQ(data.samples.size(), DataRows(Fixture(file)));
    EXPECT_EQ(data.version, std::string(file).find("v2") != std::string::npos ? 2 : 1);
    const HandTrackingSample& first = data.samples[0];
    EXPECT_EQ(first.timestamp_us, 1762609162);
    EXPECT_DOUBLE_EQ(first.hands[kLeft].confidence, 0.999299);
    EXPECT_TRUE(first.hands[kLeft].Tracked());
    EXPECT_FALSE(first.hands[kRight].Tracked());                              // confidence -1
    EXPECT_DOUBLE_EQ(first.hands[kLeft].landmarks_device[0].x(), 0.0645316);  // thumb fingertip
    EXPECT_DOUBLE_EQ(first.hands[kLeft].landmarks_device[kAriaWrist].z(), 0.247045);
    EXPECT_TRUE(data.samples[1].hands[kRight].Tracked());
    EXPECT_FALSE(data.samples[7].hands[kLeft].Tracked());
  }
}

TEST(AriaHandLandmarks, MappingPutsWristAndFingertipsWhereMediaPipeHasThem) {
  AriaLandmarks aria;
  for (int k = 0; k < kAriaLandmarkCount; ++k) aria[k] = Eigen::Vector3d(k, 10.0 * k, 100.0 * k);
  const MediaPipeJoints mp = MediaPipeFromAria(aria);
  EXPECT_EQ(mp[joint::kWrist], aria[kAriaWrist]);
  EXPECT_EQ(mp[4], aria[0]);   // thumb tip
  EXPECT_EQ(mp[8], aria[1]);   // index tip
  EXPECT_EQ(mp[12], aria[2]);  // middle tip
  EXPECT_EQ(mp[16], aria[3]);  // ring tip
  EXPECT_EQ(mp[20], aria[4]);  // pinky tip
  EXPECT_EQ(mp[2], aria[6]);   // thumb MCP <- thumb intermediate
  EXPECT_EQ(mp[3], aria[7]);   // thumb IP <- thumb distal
  for (int finger = 0; finger < 4; ++finger)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(mp[5 + 4 * finger + k], aria[8 + 3 * finger + k]);
  // Every Aria landmark but the palm centre is used exactly once.
  std::set<int> used;
  for (int a : kMediaPipeFromAria) {
    if (a >= 0) {
      EXPECT_TRUE(used.insert(a).second);
    }
  }
  EXPECT_EQ(used.size(), 20u);
  EXPECT_FALSE(used.count(kAriaPalmCentre));
  // The estimated CMC lies on the wrist -> thumb MCP segment.
  const Eigen::Vector3d expected_cmc = aria[5] + kThumbCmcFractionFromWrist * (aria[6] - aria[5]);
  EXPECT_NEAR((mp[joint::kThumbCmc] - expected_cmc).norm(), 0.0, 1e-12);
}

TEST(AriaHandLandmarks, RealHandHasPlausibleSegments) {
  const HandTrackingData data =
      ReadHandTracking(Fixture("gen1/hand_tracking/hand_tracking_results_v2.csv"), BadRowPolicy::kFail);
  const MediaPipeJoints mp = MediaPipeFromAria(data.samples[0].hands[kLeft].landmarks_device);
  const double wrist_to_middle_mcp = (mp[9] - mp[0]).norm();
  EXPECT_GT(wrist_to_middle_mcp, 0.06);
  EXPECT_LT(wrist_to_middle_mcp, 0.12);
  for (int tip : {4, 8, 12, 16, 20}) EXPECT_GT((mp[tip] - mp[0]).norm(), (mp[tip - 3] - mp[0]).norm() * 0.9);
}

TEST(AriaWristAndPalm, BothVersionsParseAndUntrackedHandsAreFlagged) {
  const WristAndPalmData v1 =
      ReadWristAndPalmPoses(Fixture("gen1/hand_tracking/wrist_and_palm_poses.csv"), BadRowPolicy::kFail);
  const WristAndPalmData v2 =
      ReadWristAndPalmPoses(Fixture("gen1/hand_tracking/wrist_and_palm_poses_v2.csv"), BadRowPolicy::kFail);
  EXPECT_EQ(v1.version, 1);
  EXPECT_EQ(v2.version, 2);
  EXPECT_EQ(v1.samples.size(), DataRows(Fixture("gen1/hand_tracking/wrist_and_palm_poses.csv")));
  EXPECT_EQ(v2.samples.size(), DataRows(Fixture("gen1/hand_tracking/wrist_and_palm_poses_v2.csv")));
  EXPECT_EQ(v1.samples.size(), 122u);
  EXPECT_FALSE(v1.samples[0].hands[kLeft].Tracked());
  EXPECT_FALSE(v1.samples[0].hands[kLeft].normals.has_value());
  EXPECT_TRUE(v2.samples[0].hands[kLeft].normals.has_value());
  size_t tracked_right = 0;
  for (const auto& s : v1.samples) {
    if (!s.hands[kRight].Tracked()) continue;
    ++tracked_right;
    EXPECT_GT(s.hands[kRight].confidence, 0.0);
    EXPECT_GT((s.hands[kRight].wrist_device - s.hands[kRight].palm_device).norm(), 0.02);
  }
  EXPECT_GT(tracked_right, 0u);
  const auto& row = v1.samples[109];  // line 111: tracking_timestamp_us 159402529
  EXPECT_EQ(row.timestamp_us, 159402529);
  EXPECT_DOUBLE_EQ(row.hands[kRight].confidence, 0.996126);
  EXPECT_DOUBLE_EQ(row.hands[kRight].palm_device.y(), -0.303017);
}

}  // namespace
}  // namespace gazecast::aria
