// gazecast-viz without DDS: the rendered pixels, the view fitting, the scene state and the video file.
#include <gtest/gtest.h>

#include <unistd.h>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "device_output.hpp"
#include "gazecast/dds/convert.hpp"
#include "scene_state.hpp"
#include "top_view_renderer.hpp"
#include "video_file.hpp"

namespace gazecast::viz {
namespace {

// Both hands with every joint at the given palm positions, so PalmPosition returns them exactly.
Pose HandsAt(const Eigen::Vector3d& left, const Eigen::Vector3d& right) {
  Pose pose;
  for (int j = 0; j < kJointsPerHand; ++j) {
    pose.segment<3>(3 * j) = left;
    pose.segment<3>(kHandDims + 3 * j) = right;
  }
  return pose;
}

SceneObject Object(int id, const std::string& label, std::vector<Eigen::Vector3d> keypoints) {
  SceneObject o;
  o.id = id;
  o.label = label;
  o.keypoints = std::move(keypoints);
  return o;
}

constexpr double kPi = 3.14159265358979323846;
const Eigen::Vector3d kLeftPalm(-0.25, 0.12, 0.05);

// A right-hand reach towards the book (id 3) with the gaze on the table between hand and book.
VizSnapshot ReachSnapshot() {
  VizSnapshot s;
  s.device_id = "glasses-1";
  s.forecast_number = 7;
  s.objects = {
      Object(3, "book", {{0.12, 0.38, 0.03}, {0.27, 0.38, 0.03}, {0.27, 0.60, 0.03}, {0.12, 0.60, 0.03}}),
      Object(5, "pen", {{-0.30, 0.40, 0.005}, {-0.20, 0.46, 0.005}}),
      Object(6, "earphone", {{-0.05, 0.58, 0.012}})};
  s.gaze_valid = true;
  s.gaze = {-0.05, 0.35, 0.0};
  for (int i = 0; i < 20; ++i) {
    s.palm_trails[1].push_back({0.10 + 0.002 * i, 0.05 + 0.006 * i, 0.1});
    s.palm_trails[0].push_back(kLeftPalm);
  }
  Forecast& f = s.forecast.forecast;
  for (int i = 1; i <= 10; ++i)
    f.frames.push_back(HandsAt(kLeftPalm, {0.14 + 0.003 * i, 0.17 + 0.014 * i, 0.1}));
  f.end_pose = f.frames.back();
  f.moving_hand = Side::kRight;
  f.target_object_id = 3;
  f.target_probability = 0.83;
  f.time_to_contact = 0.42;
  s.forecast.input_frames = 20;
  s.forecast.model_id = "constant-velocity";
  s.forecast.variant = "baseline";
  return s;
}

RenderOptions Options() {
  RenderOptions o;
  o.extent = {-0.5, 0.5, -0.1, 0.7};
  return o;
}

bool Near(const cv::Vec3b& pixel, const cv::Scalar& colour, int tolerance = 12) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(pixel[c] - static_cast<int>(colour[c])) > tolerance) return false;
  return true;
}

// Pixels of `colour` within `radius` px of `centre`.
int CountNear(const cv::Mat& image, cv::Point2d centre, int radius, const cv::Scalar& colour) {
  int count = 0;
  for (int y = static_cast<int>(centre.y) - radius; y <= static_cast<int>(centre.y) + radius; ++y)
    for (int x = static_cast<int>(centre.x) - radius; x <= static_cast<int>(centre.x) + radius; ++x)
      if (x >= 0 && y >= 0 && x < image.cols && y < image.rows && Near(image.at<cv::Vec3b>(y, x), colour))
        ++count;
  return count;
}

int CountIn(const cv::Mat& image, const cv::Rect& area, const cv::Scalar& colour) {
  int count = 0;
  for (int y = area.y; y < area.br().y; ++y)
    for (int x = area.x; x < area.br().x; ++x)
      if (Near(image.at<cv::Vec3b>(y, x), colour)) ++count;
  return count;
}

class VizRender : public ::testing::Test {
 protected:
  VizSnapshot snapshot = ReachSnapshot();
  RenderOptions options = Options();
  TopViewProjection view{options.extent, PlotAreaFor(options.image_size)};
};

TEST_F(VizRender, ImageHasTheRequestedSizeAndIsColour) {
  options.image_size = {800, 600};
  const cv::Mat image = RenderTopView(snapshot, options);
  EXPECT_EQ(image.cols, 800);
  EXPECT_EQ(image.rows, 600);
  EXPECT_EQ(image.type(), CV_8UC3);
}

TEST_F(VizRender, ProjectionKeepsOneScaleAndShowsTheExtent) {
  const ViewExtent& shown = view.Shown();
  EXPECT_LE(shown.x_min, options.extent.x_min + 1e-9);
  EXPECT_GE(shown.x_max, options.extent.x_max - 1e-9);
  EXPECT_LE(shown.y_min, options.extent.y_min + 1e-9);
  EXPECT_GE(shown.y_max, options.extent.y_max - 1e-9);
  const cv::Point2d origin = view.ToPixel({0, 0, 0});
  const cv::Point2d right = view.ToPixel({0.1, 0, 0}), away = view.ToPixel({0, 0.1, 0});
  EXPECT_NEAR(right.x - origin.x, 0.1 * view.PixelsPerMetre(), 1e-9);
  EXPECT_NEAR(origin.y - away.y, 0.1 * view.PixelsPerMetre(), 1e-9);  // away from the subject is up
  EXPECT_DOUBLE_EQ(view.ToPixel({0.2, 0.3, 0.0}).x, view.ToPixel({0.2, 0.3, 5.0}).x);  // z is dropped
}

TEST_F(VizRender, TargetStarAndDashedZoneSurroundTheTarget) {
  const cv::Mat image = RenderTopView(snapshot, options);
  const cv::Point2d target = view.ToPixel(snapshot.objects[0].Centre());
  EXPECT_TRUE(Near(image.at<cv::Vec3b>(cv::Point(target)), colour::kTarget));
  EXPECT_GT(CountNear(image, target, 10, colour::kTarget), 80);

  const double radius = options.zone_radius * view.PixelsPerMetre();
  int dashes_hit = 0;
  constexpr int kSamples = 72;
  for (int i = 0; i < kSamples; ++i) {
    const double a = 2 * kPi * i / kSamples;
    const cv::Point2d on_circle = target + radius * cv::Point2d(std::cos(a), std::sin(a));
    if (CountNear(image, on_circle, 1, colour::kTargetOutline) > 0) ++dashes_hit;
  }
  EXPECT_GT(dashes_hit, kSamples / 3);       // the dashes
  EXPECT_LT(dashes_hit, kSamples * 9 / 10);  // and the gaps between them
}

TEST_F(VizRender, NoTargetMarkWithoutATarget) {
  snapshot.forecast.forecast.target_object_id = -1;
  const cv::Mat image = RenderTopView(snapshot, options);
  EXPECT_EQ(CountIn(image, view.PlotArea(), colour::kTarget), 0);
}

TEST_F(VizRender, PredictedPalmsAreRedForTheRightHandAndBlueForTheLeft) {
  const cv::Mat image = RenderTopView(snapshot, options);
  for (const Pose& pose : snapshot.forecast.forecast.frames) {
    const cv::Point right = view.ToPixel(PalmPosition(pose, Side::kRight));
    EXPECT_TRUE(Near(image.at<cv::Vec3b>(right), colour::kPredictedRight)) << right;
  }
  const cv::Point left = view.ToPixel(kLeftPalm);
  EXPECT_GT(CountNear(image, left, 3, colour::kPredictedLeft), 10);
  EXPECT_EQ(CountNear(image, left, 3, colour::kPredictedRight), 0);
}

TEST_F(VizRender, ObservedTrailAndGazeAreDrawn) {
  const cv::Mat image = RenderTopView(snapshot, options);
  EXPECT_TRUE(Near(image.at<cv::Vec3b>(cv::Point(view.ToPixel(snapshot.gaze))), colour::kGaze));
  // The oldest part of the right trail, far from the forecast: a faded light red.
  const cv::Point2d old_a = view.ToPixel(snapshot.palm_trails[1][2]),
                    old_b = view.ToPixel(snapshot.palm_trails[1][3]);
  const cv::Vec3b trail = image.at<cv::Vec3b>(cv::Point(0.5 * (old_a + old_b)));
  EXPECT_GT(trail[2], trail[0] + 4) << trail;  // more red than blue
  EXPECT_FALSE(Near(trail, colour::kTable, 3)) << trail;
}

TEST_F(VizRender, AxesAreDrawnAlongTheLeftAndBottomEdges) {
  const cv::Mat image = RenderTopView(snapshot, options);
  const cv::Rect& area = view.PlotArea();
  int left_axis = 0, bottom_axis = 0;
  for (int y = area.y; y < area.br().y; ++y)
    left_axis += Near(image.at<cv::Vec3b>(y, area.x), colour::kAxis, 20);
  for (int x = area.x; x < area.br().x; ++x)
    bottom_axis += Near(image.at<cv::Vec3b>(area.br().y, x), colour::kAxis, 20);
  EXPECT_GT(left_axis, area.height * 9 / 10);
  EXPECT_GT(bottom_axis, area.width * 9 / 10);
  // A tick below the axis at x = 0.
  const int tick_x = static_cast<int>(std::lround(view.ToPixel({0, 0, 0}).x));
  EXPECT_TRUE(Near(image.at<cv::Vec3b>(area.br().y + 4, tick_x), colour::kAxis, 40));
}

TEST_F(VizRender, ObjectsOfOneTwoAndFourKeyPointsAreDrawn) {
  snapshot.forecast.forecast.target_object_id = -1;
  const cv::Mat image = RenderTopView(snapshot, options);
  const cv::Vec3b table = image.at<cv::Vec3b>(cv::Point(view.ToPixel({0.45, 0.65, 0})));
  EXPECT_TRUE(Near(table, colour::kTable, 3)) << table;
  for (const auto& object : snapshot.objects) {
    const cv::Vec3b at_object = image.at<cv::Vec3b>(cv::Point(view.ToPixel(object.keypoints[0])));
    EXPECT_FALSE(Near(at_object, colour::kTable, 3)) << object.label;
  }
}

TEST(VizExtent, FitGrowsOntoTheTenCentimetreGridAroundEverything) {
  VizSnapshot s = ReachSnapshot();
  s.objects.push_back(Object(9, "bottle", {{0.93, 0.2, 0.0}, {0.93, 0.2, 0.22}}));
  const ViewExtent fitted = FitExtent(s, {-0.5, 0.5, -0.1, 0.7});
  EXPECT_NEAR(fitted.x_max, 1.1, 1e-9);  // 0.93 + margin, rounded up
  EXPECT_NEAR(fitted.x_min, -0.5, 1e-9);
  EXPECT_NEAR(fitted.y_min, -0.1, 1e-9);
  EXPECT_NEAR(fitted.y_max, 0.7, 1e-9);
  s.gaze = {50.0, 50.0, 0.0};  // beyond the workspace: ignored
  EXPECT_NEAR(FitExtent(s, {-0.5, 0.5, -0.1, 0.7}).y_max, 0.7, 1e-9);
}

gazecast_msgs::msg::Hands HandsMessage(const std::string& device, double stamp,
                                       const Eigen::Vector3d& right) {
  Frame frame;
  frame.joints = HandsAt(Eigen::Vector3d::Zero(), right);
  frame.tracked[1] = true;
  return dds::ToHandsMessage(frame, device, 0, stamp);
}

gazecast_msgs::msg::Forecast ForecastMessage(const std::string& device, double stamp) {
  gazecast_msgs::msg::Forecast m;
  m.header(dds::MakeHeader(stamp));
  m.device_id(device);
  m.frames().push_back(dds::ToHandPose(HandsAt(Eigen::Vector3d::Zero(), {0.2, 0.3, 0.1})));
  m.end_pose(m.frames().back());
  m.moving_hand(1);
  m.target_object_id(3);
  m.model_id("constant-velocity");
  return m;
}

TEST(VizSceneState, TrailHoldsTheLastSecondsUpToTheForecastAndEveryNthIsRendered) {
  SceneState state({2, 1.5});
  constexpr double kStart = 1000.0;
  for (int i = 0; i <= 90; ++i) state.OnHands(HandsMessage("a", kStart + i / 30.0, {0.01 * i, 0.2, 0.1}));
  Frame gaze_frame;
  gaze_frame.gaze = {0.1, 0.5, 0.0};
  gaze_frame.gaze_valid = true;
  state.OnGaze(dds::ToGazeMessage(gaze_frame, "a", kStart + 2.9));
  state.OnObjects(
      dds::ToObjectsMessage({Object(3, "book", {{0.1, 0.4, 0}, {0.2, 0.4, 0}, {0.2, 0.5, 0}})}, "a", kStart));
  for (int k = 0; k < 3; ++k)
    state.OnForecast(ForecastMessage("a", kStart + 2.0));  // samples after 2.0 s exist

  const auto snapshots = state.TakePending(std::chrono::milliseconds(0));
  ASSERT_EQ(snapshots.size(), 2u);  // forecasts 1 and 3 of 3
  EXPECT_EQ(snapshots[0].forecast_number, 1);
  EXPECT_EQ(snapshots[1].forecast_number, 3);
  const VizSnapshot& s = snapshots[0];
  EXPECT_EQ(s.device_id, "a");
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_TRUE(s.palm_trails[0].empty());    // the left hand was never tracked
  ASSERT_EQ(s.palm_trails[1].size(), 46u);  // frames 15..60: 1.5 s up to the forecast's stamp
  EXPECT_NEAR(s.palm_trails[1].back().x(), 0.60, 1e-9);
  EXPECT_FALSE(s.gaze_valid);  // the only gaze sample came after the forecast's stamp
  EXPECT_EQ(s.forecast.forecast.frames.size(), 1u);
  EXPECT_EQ(s.forecast.forecast.target_object_id, 3);
  EXPECT_TRUE(state.AnyForecast());
}

TEST(VizSceneState, TrailStartsOverAfterAJumpOrAGap) {
  SceneState state({1, 1.5});
  constexpr double kStart = 50.0;
  for (int i = 0; i < 10; ++i) state.OnHands(HandsMessage("a", kStart + i / 30.0, {-0.2, 0.3, 0.1}));
  for (int i = 10; i < 20; ++i)
    state.OnHands(HandsMessage("a", kStart + i / 30.0, {0.2 + 0.001 * i, 0.1, 0.1}));
  state.OnForecast(ForecastMessage("a", kStart + 19 / 30.0));
  for (int i = 40; i < 45; ++i)
    state.OnHands(HandsMessage("a", kStart + i / 30.0, {0.2, 0.1, 0.1}));  // 0.7 s later
  state.OnForecast(ForecastMessage("a", kStart + 44 / 30.0));
  const auto snapshots = state.TakePending(std::chrono::milliseconds(0));
  ASSERT_EQ(snapshots.size(), 2u);
  EXPECT_EQ(snapshots[0].palm_trails[1].size(), 10u);  // only the samples after the 0.4 m jump
  EXPECT_EQ(snapshots[1].palm_trails[1].size(), 5u);   // only the samples after the gap
}

TEST(VizSceneState, BadObjectsAndForecastsAreCountedNotKept) {
  SceneState state({1, 1.5});
  gazecast_msgs::msg::Objects objects = dds::ToObjectsMessage({Object(1, "pen", {{0, 0.3, 0}})}, "a", 1.0);
  objects.objects()[0].keypoint_count(0);
  state.OnObjects(objects);
  gazecast_msgs::msg::Forecast forecast = ForecastMessage("a", 1.0);
  forecast.end_pose().joints()[5] = std::nan("");
  state.OnForecast(forecast);
  EXPECT_EQ(state.Counters().rejected, 2u);
  EXPECT_TRUE(state.TakePending(std::chrono::milliseconds(0)).empty());
  EXPECT_FALSE(state.AnyForecast());
}

TEST(VizOutput, WritesNumberedPngsAndAVideo) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("gazecast_viz_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  DeviceOutput output("glasses/1", {dir, true, 10.0});
  RenderOptions options = Options();
  options.image_size = {640, 480};
  const cv::Mat image = RenderTopView(ReachSnapshot(), options);
  for (int i = 0; i < 3; ++i) output.Write(image);
  EXPECT_TRUE(std::filesystem::exists(dir / "glasses_1" / "frame_00003.png"));
  EXPECT_EQ(cv::imread((dir / "glasses_1" / "frame_00001.png").string()).size(), image.size());
  const auto video = output.Finish();
  ASSERT_FALSE(video.empty());
  EXPECT_TRUE(video == dir / "glasses_1.mp4" || video == dir / "glasses_1.avi") << video;
  cv::VideoCapture readback(video.string());
  ASSERT_TRUE(readback.isOpened()) << video;
  cv::Mat frame;
  int frames = 0;
  while (readback.read(frame)) {
    EXPECT_EQ(frame.size(), image.size());
    ++frames;
  }
  EXPECT_EQ(frames, 3);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gazecast::viz
