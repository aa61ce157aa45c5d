// The paper's Figure 5 as a picture: a top view of the table (x right, y away from the subject, metres;
// z dropped) with objects, gaze, observed palm trails, predicted palm positions and the target zone.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "viz_snapshot.hpp"

namespace gazecast::viz {

// A rectangle of the table plane, m.
struct ViewExtent {
  double x_min = -0.5, x_max = 0.5, y_min = 0.0, y_max = 0.7;

  ViewExtent United(const ViewExtent& other) const;
};

struct RenderOptions {
  cv::Size image_size{1000, 820};
  ViewExtent extent;  // the view shows at least this, more along one axis to keep x and y to one scale
  double zone_radius = 0.08;   // m, the target zone around the target object's centre
  double trail_seconds = 1.5;  // only for the legend: how much history the trails hold
};

// Table metres to image pixels, one scale for x and y, the extent centred in the plot area.
class TopViewProjection {
 public:
  TopViewProjection(const ViewExtent& extent, const cv::Rect& plot_area);

  cv::Point2d ToPixel(const Eigen::Vector3d& point) const;
  double PixelsPerMetre() const { return pixels_per_metre_; }
  // What the plot area covers, m: the requested extent grown along one axis.
  const ViewExtent& Shown() const { return shown_; }
  const cv::Rect& PlotArea() const { return plot_area_; }

 private:
  cv::Rect plot_area_;
  ViewExtent shown_;
  double pixels_per_metre_ = 1.0;
};

// The part of an image of that size that shows the table (the rest holds caption, ticks and legend).
cv::Rect PlotAreaFor(const cv::Size& image_size);

// The smallest extent on a 0.1 m grid holding `at_least` and every object, gaze point and palm of the
// snapshot (each with a margin), capped at +-3 m.
ViewExtent FitExtent(const VizSnapshot& snapshot, const ViewExtent& at_least);

cv::Mat RenderTopView(const VizSnapshot& snapshot, const RenderOptions& options);

// Colours (BGR), public so that tests can look for them.
namespace colour {
const cv::Scalar kPredictedRight(40, 40, 215);
const cv::Scalar kPredictedLeft(200, 90, 20);
const cv::Scalar kObservedRight(150, 150, 245);
const cv::Scalar kObservedLeft(235, 190, 150);
const cv::Scalar kGaze(170, 40, 150);
const cv::Scalar kTarget(0, 190, 255);
const cv::Scalar kTargetOutline(0, 110, 180);
const cv::Scalar kAxis(60, 60, 60);
const cv::Scalar kTable(236, 242, 246);
const cv::Scalar kBackground(255, 255, 255);
}  // namespace colour

}  // namespace gazecast::viz
