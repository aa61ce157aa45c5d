#include "top_view_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

namespace gazecast::viz {
namespace {

constexpr int kMarginLeft = 74, kMarginRight = 24, kMarginTop = 84, kMarginBottom = 92;
constexpr double kPi = 3.14159265358979323846;
constexpr double kTickMetres = 0.1;
constexpr double kExtentLimit = 3.0;     // m, the server's workspace limit
constexpr double kFitMargin = 0.08;      // m around every drawn point when fitting the view
constexpr double kBottleRadius = 0.035;  // m, an upright two-key-point object seen from above
constexpr double kMinArrowPixels = 26.0;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

const cv::Scalar kGrid(218, 224, 228);
const cv::Scalar kObjectFill(205, 212, 216);
const cv::Scalar kObjectOutline(85, 85, 85);
const cv::Scalar kText(40, 40, 40);
const cv::Scalar kWhite(255, 255, 255);

cv::Point Round(const cv::Point2d& p) {
  return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))};
}

bool Drawable(const Eigen::Vector3d& p) {
  return p.allFinite() && !p.isZero(0.0);
}

// Text with a white halo, readable on any background.
void PutText(cv::Mat& image, const std::string& text, cv::Point origin, double scale,
             const cv::Scalar& colour, int thickness = 1) {
  cv::putText(image, text, origin, kFont, scale, kWhite, thickness + 3, cv::LINE_AA);
  cv::putText(image, text, origin, kFont, scale, colour, thickness, cv::LINE_AA);
}

void PutTextCentred(cv::Mat& image, const std::string& text, cv::Point centre, double scale,
                    const cv::Scalar& colour, int thickness = 1) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, thickness, &baseline);
  PutText(image, text, {centre.x - size.width / 2, centre.y + size.height / 2}, scale, colour, thickness);
}

std::string Format(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

const SceneObject* FindObject(const std::vector<SceneObject>& objects, int id) {
  for (const auto& o : objects)
    if (o.id == id) return &o;
  return nullptr;
}

// The hands whose forecast is drawn: the moving one, and any hand that was tracked lately.
bool ShowsForecastOf(const VizSnapshot& s, Side side) {
  return side == s.forecast.forecast.moving_hand || !s.palm_trails[static_cast<int>(side)].empty();
}

std::vector<Eigen::Vector3d> PredictedPalms(const VizSnapshot& s, Side side) {
  std::vector<Eigen::Vector3d> palms;
  for (const Pose& pose : s.forecast.forecast.frames) {
    const Eigen::Vector3d palm = PalmPosition(pose, side);
    if (Drawable(palm)) palms.push_back(palm);
  }
  return palms;
}

void DrawDashedCircle(cv::Mat& image, cv::Point centre, int radius, const cv::Scalar& colour, int thickness) {
  const int dashes = std::max(8, static_cast<int>(2.0 * kPi * radius / 18.0));
  const double step = 360.0 / dashes;
  for (int i = 0; i < dashes; ++i)
    cv::ellipse(image, centre, {radius, radius}, 0.0, i * step, i * step + 0.5 * step, colour, thickness,
                cv::LINE_AA);
}

void DrawStar(cv::Mat& image, cv::Point2d centre, double outer_radius) {
  std::vector<cv::Point> corners;
  for (int i = 0; i < 10; ++i) {
    const double r = i % 2 == 0 ? outer_radius : 0.42 * outer_radius;
    const double angle = -kPi / 2 + i * kPi / 5;
    corners.push_back(Round(centre + cv::Point2d(r * std::cos(angle), r * std::sin(angle))));
  }
  cv::fillPoly(image, std::vector<std::vector<cv::Point>>{corners}, colour::kTarget, cv::LINE_AA);
  cv::polylines(image, std::vector<std::vector<cv::Point>>{corners}, true, colour::kTargetOutline, 1,
                cv::LINE_AA);
}

void DrawArrow(cv::Mat& image, cv::Point2d from, cv::Point2d to, const cv::Scalar& colour) {
  const double length = cv::norm(to - from);
  if (length < 1.0) return;
  cv::arrowedLine(image, Round(from), Round(to), colour, 2, cv::LINE_AA, 0, std::min(0.6, 11.0 / length));
}

void DrawGridAndAxes(cv::Mat& image, const TopViewProjection& view) {
  const cv::Rect& area = view.PlotArea();
  const ViewExtent& shown = view.Shown();
  cv::rectangle(image, area, colour::kTable, cv::FILLED);
  const auto ticks = [](double from, double to) {
    std::vector<double> values;
    for (long k = std::lround(std::ceil(from / kTickMetres - 1e-9)); k * kTickMetres <= to + 1e-9; ++k)
      values.push_back(k * kTickMetres);
    return values;
  };
  for (double x : ticks(shown.x_min, shown.x_max)) {
    const int px = Round(view.ToPixel({x, shown.y_min, 0})).x;
    cv::line(image, {px, area.y}, {px, area.br().y}, kGrid, 1);
    cv::line(image, {px, area.br().y}, {px, area.br().y + 6}, colour::kAxis, 2);
    PutTextCentred(image, Format("%.1f", x + 0.0), {px, area.br().y + 18}, 0.45, kText);
  }
  for (double y : ticks(shown.y_min, shown.y_max)) {
    const int py = Round(view.ToPixel({shown.x_min, y, 0})).y;
    cv::line(image, {area.x, py}, {area.br().x, py}, kGrid, 1);
    cv::line(image, {area.x - 6, py}, {area.x, py}, colour::kAxis, 2);
    int baseline = 0;
    const std::string label = Format("%.1f", y + 0.0);
    const cv::Size size = cv::getTextSize(label, kFont, 0.45, 1, &baseline);
    PutText(image, label, {area.x - 10 - size.width, py + size.height / 2}, 0.45, kText);
  }
  cv::line(image, {area.x, area.y}, {area.x, area.br().y}, colour::kAxis, 2);
  cv::line(image, {area.x, area.br().y}, {area.br().x, area.br().y}, colour::kAxis, 2);
  PutTextCentred(image, "x (m)", {area.x + area.width / 2, area.br().y + 40}, 0.5, kText);

  // The y label runs up the left margin.
  const std::string y_label = "y (m), away from the subject";
  int baseline = 0;
  const cv::Size size = cv::getTextSize(y_label, kFont, 0.5, 1, &baseline);
  cv::Mat label(size.height + baseline + 4, size.width + 4, CV_8UC3, colour::kBackground);
  cv::putText(label, y_label, {2, size.height + 2}, kFont, 0.5, kText, 1, cv::LINE_AA);
  cv::rotate(label, label, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int top = area.y + std::max(0, (area.height - label.rows) / 2);
  if (label.rows <= area.height && label.cols <= area.x)
    label.copyTo(image(cv::Rect(4, top, label.cols, label.rows)));
}

void DrawSubject(cv::Mat& plot, const TopViewProjection& view, cv::Point offset) {
  const cv::Point origin = Round(view.ToPixel({0, 0, 0})) - offset;
  const cv::Scalar body(175, 175, 175);
  cv::ellipse(plot, origin, {34, 34}, 0, 180, 360, body, cv::FILLED, cv::LINE_AA);
  PutTextCentred(plot, "subject", origin + cv::Point(0, -12), 0.42, kText);
}

void DrawTargetZone(cv::Mat& plot, const VizSnapshot& s, const TopViewProjection& view, cv::Point offset,
                    double zone_radius) {
  const SceneObject* target = FindObject(s.objects, s.forecast.forecast.target_object_id);
  if (!target) return;
  const cv::Point centre = Round(view.ToPixel(target->Centre())) - offset;
  const int radius = std::max(4, static_cast<int>(std::lround(zone_radius * view.PixelsPerMetre())));
  cv::Mat tinted = plot.clone();
  cv::circle(tinted, centre, radius, colour::kTarget, cv::FILLED, cv::LINE_AA);
  cv::addWeighted(tinted, 0.18, plot, 0.82, 0.0, plot);
}

void DrawObjects(cv::Mat& plot, const VizSnapshot& s, const TopViewProjection& view, cv::Point offset) {
  const double ppm = view.PixelsPerMetre();
  for (const auto& object : s.objects) {
    std::vector<cv::Point> points;
    for (const auto& k : object.keypoints) points.push_back(Round(view.ToPixel(k)) - offset);
    if (points.empty()) continue;
    const cv::Point centre = Round(view.ToPixel(object.Centre())) - offset;
    // Labels go under the shape, except on flat outlines that are not the target (whose centre has the star).
    int lowest = centre.y;
    for (const cv::Point& p : points) lowest = std::max(lowest, p.y);
    if (points.size() >= 3) {
      cv::fillPoly(plot, std::vector<std::vector<cv::Point>>{points}, kObjectFill, cv::LINE_AA);
      cv::polylines(plot, std::vector<std::vector<cv::Point>>{points}, true, kObjectOutline, 2, cv::LINE_AA);
      if (object.id != s.forecast.forecast.target_object_id) lowest = centre.y - 13;
    } else if (points.size() == 2 && cv::norm(points[0] - points[1]) >= 4.0) {
      cv::line(plot, points[0], points[1], kObjectOutline, 8, cv::LINE_AA);
      cv::line(plot, points[0], points[1], kObjectFill, 4, cv::LINE_AA);
      lowest += 4;
    } else {
      const int radius = points.size() == 2 ? std::max(5, static_cast<int>(kBottleRadius * ppm)) : 6;
      cv::circle(plot, centre, radius, kObjectFill, cv::FILLED, cv::LINE_AA);
      cv::circle(plot, centre, radius, kObjectOutline, 2, cv::LINE_AA);
      lowest = centre.y + radius;
    }
    PutTextCentred(plot, object.label + " (" + std::to_string(object.id) + ")", {centre.x, lowest + 13}, 0.45,
                   kText);
  }
}

void DrawTrail(cv::Mat& plot, const std::vector<Eigen::Vector3d>& trail, const cv::Scalar& colour,
               const TopViewProjection& view, cv::Point offset) {
  for (size_t i = 1; i < trail.size(); ++i) {
    const double age = 1.0 - static_cast<double>(i) / trail.size();  // 0 newest, towards 1 oldest
    const cv::Scalar faded = colour * (1.0 - 0.7 * age) + colour::kTable * (0.7 * age);
    cv::line(plot, Round(view.ToPixel(trail[i - 1])) - offset, Round(view.ToPixel(trail[i])) - offset, faded,
             3, cv::LINE_AA);
  }
  if (trail.empty()) return;
  const cv::Point now = Round(view.ToPixel(trail.back())) - offset;
  cv::circle(plot, now, 7, colour, cv::FILLED, cv::LINE_AA);
  cv::circle(plot, now, 7, colour::kAxis, 1, cv::LINE_AA);
}

void DrawPrediction(cv::Mat& plot, const VizSnapshot& s, Side side, const cv::Scalar& colour,
                    const TopViewProjection& view, cv::Point offset) {
  const std::vector<Eigen::Vector3d> palms = PredictedPalms(s, side);
  if (palms.empty()) return;
  const auto pixel = [&](const Eigen::Vector3d& p) { return view.ToPixel(p) - cv::Point2d(offset); };
  const auto& trail = s.palm_trails[static_cast<int>(side)];
  for (const auto& palm : palms) cv::circle(plot, Round(pixel(palm)), 2, colour, cv::FILLED, cv::LINE_AA);
  // Every frame is a small dot; arrows link the ones at least kMinArrowPixels apart, so that they stay
  // visible.
  cv::Point2d marker = trail.empty() ? pixel(palms.front()) : pixel(trail.back());
  for (size_t i = 0; i < palms.size(); ++i) {
    const cv::Point2d p = pixel(palms[i]);
    if (cv::norm(p - marker) >= kMinArrowPixels || i + 1 == palms.size()) {
      DrawArrow(plot, marker, p, colour);
      cv::circle(plot, Round(p), 4, colour, cv::FILLED, cv::LINE_AA);
      marker = p;
    }
  }
  const Eigen::Vector3d end = PalmPosition(s.forecast.forecast.end_pose, side);
  if (Drawable(end)) {
    cv::circle(plot, Round(pixel(end)), 9, kWhite, cv::FILLED, cv::LINE_AA);
    cv::circle(plot, Round(pixel(end)), 7, colour, cv::FILLED, cv::LINE_AA);
  }
}

void DrawGaze(cv::Mat& plot, const VizSnapshot& s, const TopViewProjection& view, cv::Point offset) {
  if (!s.gaze_valid) return;
  const cv::Point p = Round(view.ToPixel(s.gaze)) - offset;
  cv::circle(plot, p, 11, kWhite, cv::FILLED, cv::LINE_AA);
  cv::circle(plot, p, 9, colour::kGaze, cv::FILLED, cv::LINE_AA);
  cv::line(plot, p + cv::Point(-16, 0), p + cv::Point(-11, 0), colour::kGaze, 2, cv::LINE_AA);
  cv::line(plot, p + cv::Point(11, 0), p + cv::Point(16, 0), colour::kGaze, 2, cv::LINE_AA);
  cv::line(plot, p + cv::Point(0, -16), p + cv::Point(0, -11), colour::kGaze, 2, cv::LINE_AA);
  cv::line(plot, p + cv::Point(0, 11), p + cv::Point(0, 16), colour::kGaze, 2, cv::LINE_AA);
}

void DrawTargetMark(cv::Mat& plot, const VizSnapshot& s, const TopViewProjection& view, cv::Point offset,
                    double zone_radius) {
  const SceneObject* target = FindObject(s.objects, s.forecast.forecast.target_object_id);
  if (!target) return;
  const cv::Point2d centre = view.ToPixel(target->Centre()) - cv::Point2d(offset);
  const int radius = std::max(4, static_cast<int>(std::lround(zone_radius * view.PixelsPerMetre())));
  DrawDashedCircle(plot, Round(centre), radius, colour::kTargetOutline, 2);
  DrawStar(plot, centre, 15.0);
}

std::string HandName(Side side) {
  return side == Side::kLeft ? "left" : "right";
}

void DrawCaption(cv::Mat& image, const VizSnapshot& s) {
  const Forecast& f = s.forecast.forecast;
  std::string target = "no target";
  if (const SceneObject* o = FindObject(s.objects, f.target_object_id))
    target = "target " + o->label + " (" + std::to_string(o->id) +
             "), p = " + Format("%.2f", f.target_probability);
  else if (f.target_object_id >= 0)
    target = "target object " + std::to_string(f.target_object_id) + " (not in scene)";
  const std::string headline =
      s.device_id + "   " + target + "   contact in " + Format("%.2f s", f.time_to_contact);
  PutText(image, headline, {kMarginLeft, 32}, 0.72, kText, 2);
  std::string model = s.forecast.model_id.empty() ? "?" : s.forecast.model_id;
  if (!s.forecast.variant.empty()) model += " (" + s.forecast.variant + ")";
  const std::string details = "forecast #" + std::to_string(s.forecast_number) + " from " +
                              std::to_string(s.forecast.input_frames) + " input frames, " +
                              std::to_string(f.frames.size()) + " predicted   model " + model +
                              "   moving hand " + HandName(f.moving_hand);
  PutText(image, details, {kMarginLeft, 62}, 0.5, kText);
}

void DrawLegend(cv::Mat& image, double trail_seconds) {
  int x = kMarginLeft;
  const int y = image.rows - 16;
  const auto entry = [&](const std::string& text, const auto& draw_glyph) {
    draw_glyph(cv::Point(x + 12, y - 5));
    PutText(image, text, {x + 30, y}, 0.45, kText);
    int baseline = 0;
    x += 30 + cv::getTextSize(text, kFont, 0.45, 1, &baseline).width + 22;
  };
  entry("observed palm (" + Format("%.1f", trail_seconds) + " s)", [&](cv::Point c) {
    cv::line(image, c + cv::Point(-12, 0), c + cv::Point(0, 0), colour::kObservedRight, 3, cv::LINE_AA);
    cv::line(image, c + cv::Point(0, 0), c + cv::Point(12, 0), colour::kObservedLeft, 3, cv::LINE_AA);
  });
  entry("predicted right", [&](cv::Point c) {
    cv::arrowedLine(image, c + cv::Point(-12, 0), c + cv::Point(12, 0), colour::kPredictedRight, 2,
                    cv::LINE_AA, 0, 0.4);
  });
  entry("predicted left", [&](cv::Point c) {
    cv::arrowedLine(image, c + cv::Point(-12, 0), c + cv::Point(12, 0), colour::kPredictedLeft, 2,
                    cv::LINE_AA, 0, 0.4);
  });
  entry("gaze", [&](cv::Point c) { cv::circle(image, c, 7, colour::kGaze, cv::FILLED, cv::LINE_AA); });
  entry("target + zone", [&](cv::Point c) {
    DrawDashedCircle(image, c, 10, colour::kTargetOutline, 1);
    DrawStar(image, c, 7.0);
  });
}

}  // namespace

ViewExtent ViewExtent::United(const ViewExtent& other) const {
  return {std::min(x_min, other.x_min), std::max(x_max, other.x_max), std::min(y_min, other.y_min),
          std::max(y_max, other.y_max)};
}

TopViewProjection::TopViewProjection(const ViewExtent& extent, const cv::Rect& plot_area)
    : plot_area_(plot_area) {
  const double width = std::max(1e-3, extent.x_max - extent.x_min);
  const double height = std::max(1e-3, extent.y_max - extent.y_min);
  pixels_per_metre_ = std::min(plot_area.width / width, plot_area.height / height);
  const double shown_width = plot_area.width / pixels_per_metre_,
               shown_height = plot_area.height / pixels_per_metre_;
  const double cx = 0.5 * (extent.x_min + extent.x_max), cy = 0.5 * (extent.y_min + extent.y_max);
  shown_ = {cx - 0.5 * shown_width, cx + 0.5 * shown_width, cy - 0.5 * shown_height, cy + 0.5 * shown_height};
}

cv::Point2d TopViewProjection::ToPixel(const Eigen::Vector3d& point) const {
  return {plot_area_.x + (point.x() - shown_.x_min) * pixels_per_metre_,
          plot_area_.y + plot_area_.height - (point.y() - shown_.y_min) * pixels_per_metre_};
}

cv::Rect PlotAreaFor(const cv::Size& image_size) {
  return {kMarginLeft, kMarginTop, std::max(1, image_size.width - kMarginLeft - kMarginRight),
          std::max(1, image_size.height - kMarginTop - kMarginBottom)};
}

ViewExtent FitExtent(const VizSnapshot& snapshot, const ViewExtent& at_least) {
  ViewExtent fitted = at_least;
  const auto include = [&](const Eigen::Vector3d& p) {
    if (!Drawable(p) || std::abs(p.x()) > kExtentLimit || std::abs(p.y()) > kExtentLimit) return;
    fitted = fitted.United({p.x() - kFitMargin, p.x() + kFitMargin, p.y() - kFitMargin, p.y() + kFitMargin});
  };
  for (const auto& object : snapshot.objects)
    for (const auto& k : object.keypoints) include(k);
  if (snapshot.gaze_valid) include(snapshot.gaze);
  for (Side side : {Side::kLeft, Side::kRight}) {
    for (const auto& p : snapshot.palm_trails[static_cast<int>(side)]) include(p);
    if (!ShowsForecastOf(snapshot, side)) continue;
    for (const auto& p : PredictedPalms(snapshot, side)) include(p);
    include(PalmPosition(snapshot.forecast.forecast.end_pose, side));
  }
  const auto down = [](double v) { return std::floor(v / kTickMetres + 1e-9) * kTickMetres; };
  const auto up = [](double v) { return std::ceil(v / kTickMetres - 1e-9) * kTickMetres; };
  return {down(fitted.x_min), up(fitted.x_max), down(fitted.y_min), up(fitted.y_max)};
}

cv::Mat RenderTopView(const VizSnapshot& snapshot, const RenderOptions& options) {
  cv::Mat image(options.image_size, CV_8UC3, colour::kBackground);
  const TopViewProjection view(options.extent, PlotAreaFor(options.image_size));
  DrawGridAndAxes(image, view);

  // The table's contents are drawn into the plot area only, so anything outside the view is clipped.
  cv::Mat plot = image(view.PlotArea());
  const cv::Point offset = view.PlotArea().tl();
  DrawSubject(plot, view, offset);
  DrawTargetZone(plot, snapshot, view, offset, options.zone_radius);
  DrawObjects(plot, snapshot, view, offset);
  DrawTrail(plot, snapshot.palm_trails[0], colour::kObservedLeft, view, offset);
  DrawTrail(plot, snapshot.palm_trails[1], colour::kObservedRight, view, offset);
  if (ShowsForecastOf(snapshot, Side::kLeft))
    DrawPrediction(plot, snapshot, Side::kLeft, colour::kPredictedLeft, view, offset);
  if (ShowsForecastOf(snapshot, Side::kRight))
    DrawPrediction(plot, snapshot, Side::kRight, colour::kPredictedRight, view, offset);
  DrawGaze(plot, snapshot, view, offset);
  DrawTargetMark(plot, snapshot, view, offset, options.zone_radius);

  // Redraw the axis lines over anything that touched the plot's edge.
  const cv::Rect& area = view.PlotArea();
  cv::line(image, {area.x, area.y}, {area.x, area.br().y}, colour::kAxis, 2);
  cv::line(image, {area.x, area.br().y}, {area.br().x, area.br().y}, colour::kAxis, 2);
  DrawCaption(image, snapshot);
  DrawLegend(image, options.trail_seconds);
  return image;
}

}  // namespace gazecast::viz
