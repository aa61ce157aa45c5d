#include <gtest/gtest.h>

#include <cmath>

#include "aria_test_util.hpp"
#include "gazecast/data/aria/closed_loop_trajectory.hpp"

namespace gazecast::aria {
namespace {

using test::DataRows;
using test::Fixture;

constexpr double kPi = 3.14159265358979323846;
const char* kTrajectoryFile = "gen1/trajectory/closed_loop_trajectory_geo_missing.csv";

TEST(AriaTrajectory, FixtureParsesEveryRow) {
  ReadReport report;
  const auto trajectory = ClosedLoopTrajectory::Read(Fixture(kTrajectoryFile), BadRowPolicy::kFail, &report);
  EXPECT_EQ(trajectory.Samples().size(), 199u);
  EXPECT_EQ(trajectory.Samples().size(), DataRows(Fixture(kTrajectoryFile)));
  EXPECT_EQ(report.rows_read, 199u);
  EXPECT_EQ(trajectory.FirstTimeUs(), 149202610);
  const DevicePoseSample& first = trajectory.Samples()[0];
  EXPECT_DOUBLE_EQ(first.translation_world.y(), -0.006405);
  EXPECT_NEAR(first.rotation_world_device.w(), 0.523916109, 1e-6);
  EXPECT_NEAR(first.rotation_world_device.x(), 0.500638545, 1e-6);
}

TEST(AriaTrajectory, ExactAtSampleTimesAndUndefinedOutside) {
  ReadReport report;
  const auto trajectory = ClosedLoopTrajectory::Read(Fixture(kTrajectoryFile), BadRowPolicy::kFail, &report);
  for (const DevicePoseSample& s : trajectory.Samples()) {
    const auto pose = trajectory.WorldFromDevice(static_cast<double>(s.timestamp_us));
    ASSERT_TRUE(pose.has_value());
    EXPECT_EQ(pose->translation(), s.translation_world);
    EXPECT_NEAR((pose->linear() - s.rotation_world_device.toRotationMatrix()).norm(), 0.0, 1e-15);
  }
  EXPECT_FALSE(trajectory.WorldFromDevice(trajectory.FirstTimeUs() - 1.0).has_value());
  EXPECT_FALSE(trajectory.WorldFromDevice(trajectory.LastTimeUs() + 1.0).has_value());
  // Between two real samples the pose stays between them.
  const auto& a = trajectory.Samples()[10];
  const auto& b = trajectory.Samples()[11];
  const auto mid = trajectory.WorldFromDevice(0.5 * (a.timestamp_us + b.timestamp_us));
  ASSERT_TRUE(mid.has_value());
  EXPECT_NEAR((mid->translation() - 0.5 * (a.translation_world + b.translation_world)).norm(), 0.0, 1e-12);
  const Eigen::Quaterniond q(mid->linear());
  EXPECT_NEAR(q.angularDistance(a.rotation_world_device), q.angularDistance(b.rotation_world_device), 1e-9);
}

TEST(AriaTrajectory, SlerpsRotationAndLerpsTranslation) {
  DevicePoseSample start, end;
  start.timestamp_us = 1000;
  end.timestamp_us = 2000;
  end.translation_world = Eigen::Vector3d(1.0, -2.0, 0.5);
  end.rotation_world_device = Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));
  const ClosedLoopTrajectory trajectory({start, end});
  const auto quarter = trajectory.WorldFromDevice(1250.0);
  ASSERT_TRUE(quarter.has_value());
  EXPECT_NEAR((quarter->translation() - Eigen::Vector3d(0.25, -0.5, 0.125)).norm(), 0.0, 1e-12);
  const Eigen::AngleAxisd rotation(quarter->linear());
  EXPECT_NEAR(rotation.angle(), kPi / 8, 1e-12);  // a quarter of the way along the 90 degree turn
  EXPECT_NEAR((rotation.axis() - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);

  // q and -q are the same rotation: interpolation must take the short way, not spin through 360 degrees.
  DevicePoseSample flipped = end;
  flipped.rotation_world_device.coeffs() *= -1.0;
  const ClosedLoopTrajectory signs({start, flipped});
  EXPECT_NEAR(Eigen::AngleAxisd(signs.WorldFromDevice(1500.0)->linear()).angle(), kPi / 4, 1e-12);
}

TEST(AriaTrajectory, BadRowsAreSkippedWithLineNumbers) {
  const std::string header =
      "graph_uid,tracking_timestamp_us,utc_timestamp_ns,tx_world_device,ty_world_device,tz_world_device,"
      "qx_world_device,qy_world_device,qz_world_device,qw_world_device\n";
  const CsvTable table = CsvTable::FromText(header +
                                                "g,100,0,0,0,0,0,0,0,1\n"
                                                "g,90,0,0,0,0,0,0,0,1\n"     // line 3: time goes back
                                                "g,200,0,0,0,0,0,0,0,0\n"    // line 4: zero quaternion
                                                "g,300,0,0,0,inf,0,0,0,1\n"  // line 5: not finite
                                                "g,400,0,1,0,0,0,0,0,1\n",
                                            "traj.csv");
  ReadReport report;
  const auto trajectory = ClosedLoopTrajectory::Parse(table, BadRowPolicy::kSkip, &report);
  EXPECT_EQ(trajectory.Samples().size(), 2u);
  ASSERT_EQ(report.skipped_rows.size(), 3u);
  EXPECT_EQ(report.skipped_rows[0],
            "traj.csv:3: column tracking_timestamp_us: time does not increase (90 after 100)");
  EXPECT_EQ(report.skipped_rows[1], "traj.csv:4: column qw_world_device: zero quaternion");
  EXPECT_EQ(report.skipped_rows[2], "traj.csv:5: column tz_world_device: 'inf' is not a finite number");
  EXPECT_THROW(ClosedLoopTrajectory::Parse(table, BadRowPolicy::kFail, &report), CsvError);
}

}  // namespace
}  // namespace gazecast::aria
