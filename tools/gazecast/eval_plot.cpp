#include "eval_plot.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace gazecast::tool {

namespace {

constexpr int kPanelW = 460, kPanelH = 320, kLeft = 70, kRight = 15, kTop = 40, kBottom = 50, kLegendH = 40;

struct Series {
  std::string method;
  cv::Scalar color;  // BGR
  int thickness;
  bool dashed, bars;
};

const std::vector<Series> kSeries = {{"vqvae_floor", {150, 150, 150}, 2, true, false},
                                     {"constant_velocity", {200, 120, 30}, 1, false, false},
                                     {"min_jerk_reach", {0, 140, 255}, 1, false, false},
                                     {"none", {40, 160, 40}, 2, false, true},
                                     {"linear", {30, 30, 220}, 2, false, true}};

void DashedLine(cv::Mat& img, cv::Point2d a, cv::Point2d b, const cv::Scalar& c, int thickness) {
  const double length = cv::norm(b - a);
  for (double s = 0; s < length; s += 12) {
    const double e = std::min(length, s + 7);
    cv::line(img, a + (b - a) * (s / length), a + (b - a) * (e / length), c, thickness, cv::LINE_AA);
  }
}

void Text(cv::Mat& img, const std::string& s, cv::Point p, double scale = 0.45, int thickness = 1) {
  cv::putText(img, s, p, cv::FONT_HERSHEY_SIMPLEX, scale, {0, 0, 0}, thickness, cv::LINE_AA);
}

void Panel(cv::Mat& img, cv::Rect area, const eval::SettingResult& r, bool end_pose) {
  const cv::Rect plot(area.x + kLeft, area.y + kTop, area.width - kLeft - kRight,
                      area.height - kTop - kBottom);
  std::vector<int> lengths;
  double top = 0;
  for (const auto& s : kSeries) {
    auto it = r.summary.find(s.method);
    if (it == r.summary.end()) continue;
    for (const auto& [n, v] : end_pose ? it->second.end_pose : it->second.average) {
      if (v.folds == 0) continue;
      if (std::find(lengths.begin(), lengths.end(), n) == lengths.end()) lengths.push_back(n);
      top = std::max(top, v.mean + (s.bars ? v.std : 0));
    }
  }
  std::sort(lengths.begin(), lengths.end());
  Text(img, r.setting + (end_pose ? ": end-pose error (m)" : ": average error (m)"),
       {area.x + kLeft, area.y + 25}, 0.55, 1);
  cv::rectangle(img, plot, {0, 0, 0}, 1);
  if (lengths.empty() || top <= 0) return;
  const double step = std::pow(10.0, std::floor(std::log10(top / 4)));
  const double tick = top / step > 20 ? 5 * step : top / step > 8 ? 2 * step : step;
  top = std::ceil(top * 1.05 / tick) * tick;
  const double x0 = lengths.front(), x1 = std::max<double>(lengths.back(), x0 + 1);
  auto at = [&](double x, double y) {
    return cv::Point2d(plot.x + (x - x0) / (x1 - x0) * plot.width, plot.y + plot.height * (1 - y / top));
  };
  for (double y = 0; y <= top + 1e-12; y += tick) {
    const cv::Point2d p = at(x0, y);
    cv::line(img, p, at(x1, y), {230, 230, 230}, 1);
    char buf[16];
    std::snprintf(buf, sizeof buf, "%.3g", y);
    Text(img, buf, {plot.x - 45, static_cast<int>(p.y) + 4}, 0.4);
  }
  for (int n : lengths) {
    const cv::Point2d p = at(n, 0);
    cv::line(img, p, p + cv::Point2d(0, 5), {0, 0, 0}, 1);
    Text(img, std::to_string(n), {static_cast<int>(p.x) - 8, static_cast<int>(p.y) + 20}, 0.4);
  }
  Text(img, "input frames", {plot.x + plot.width / 2 - 45, plot.y + plot.height + 40}, 0.45);
  cv::rectangle(img, plot, {0, 0, 0}, 1);
  for (const auto& s : kSeries) {
    auto it = r.summary.find(s.method);
    if (it == r.summary.end()) continue;
    std::vector<cv::Point2d> points;
    for (const auto& [n, v] : end_pose ? it->second.end_pose : it->second.average) {
      if (v.folds == 0) continue;
      points.push_back(at(n, v.mean));
      if (s.bars && v.std > 0) {
        const cv::Point2d lo = at(n, std::max(0.0, v.mean - v.std)), hi = at(n, v.mean + v.std);
        cv::line(img, lo, hi, s.color, 1, cv::LINE_AA);
        cv::line(img, lo - cv::Point2d(3, 0), lo + cv::Point2d(3, 0), s.color, 1);
        cv::line(img, hi - cv::Point2d(3, 0), hi + cv::Point2d(3, 0), s.color, 1);
      }
    }
    for (size_t i = 0; i + 1 < points.size(); ++i) {
      if (s.dashed)
        DashedLine(img, points[i], points[i + 1], s.color, s.thickness);
      else
        cv::line(img, points[i], points[i + 1], s.color, s.thickness, cv::LINE_AA);
    }
    for (const auto& p : points)
      if (!s.dashed) cv::circle(img, p, s.thickness + 1, s.color, cv::FILLED, cv::LINE_AA);
  }
}

}  // namespace

void WriteFigure4(const std::vector<eval::SettingResult>& settings, const std::string& path) {
  const int columns = std::max<int>(1, static_cast<int>(settings.size()));
  cv::Mat img(kLegendH + 2 * kPanelH, columns * kPanelW, CV_8UC3, cv::Scalar(255, 255, 255));
  int x = 10;
  for (const auto& s : kSeries) {
    const cv::Point a(x, 22), b(x + 30, 22);
    if (s.dashed)
      DashedLine(img, a, b, s.color, s.thickness);
    else
      cv::line(img, a, b, s.color, s.thickness, cv::LINE_AA);
    const std::string label = s.method == "linear" ? "gaze (linear fusion)" : eval::MethodLabel(s.method);
    Text(img, label, {x + 36, 27});
    int baseline = 0;
    x += 36 + cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &baseline).width + 25;
  }
  for (size_t c = 0; c < settings.size(); ++c)
    for (int row = 0; row < 2; ++row)
      Panel(img, cv::Rect(static_cast<int>(c) * kPanelW, kLegendH + row * kPanelH, kPanelW, kPanelH),
            settings[c], row == 0);
  if (!cv::imwrite(path, img)) throw std::runtime_error("cannot write " + path);
}

}  // namespace gazecast::tool
