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
                                     {"gaze_reach", {0, 140, 255}, 1, false, false},
                                     {"none", {40, 160, 40}, 2, false, true},
                                     {"linear", {30, 30, 220}, 2, false, true},
                                     {"learned", {30, 30, 220}, 2, false, true},
                                     {"served", {140, 20, 120}, 3, false, true}};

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
  cv::Mat img(kLegendH + 2 * kPanelH, std::max(columns * kPanelW, 1100), CV_8UC3, cv::Scalar(255, 255, 255));
  int x = 10;
  for (const auto& s : kSeries) {
    const bool shown = std::any_of(settings.begin(), settings.end(), [&](const eval::SettingResult& r) {
      return r.summary.count(s.method) > 0;
    });
    if (!shown) continue;
    const cv::Point a(x, 22), b(x + 30, 22);
    if (s.dashed)
      DashedLine(img, a, b, s.color, s.thickness);
    else
      cv::line(img, a, b, s.color, s.thickness, cv::LINE_AA);
    const std::string label = s.method == "linear" || s.method == "learned" ? "gaze (linear fusion)"
                              : s.method == "served"                        ? "served (blend)"
                                                                            : eval::MethodLabel(s.method);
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

void WriteCurves(const std::map<std::string, eval::Curve>& methods, const std::string& title,
                 const std::string& path) {
  eval::SettingResult r;
  r.setting = title.size() > 40 ? title.substr(0, 40) + "..." : title;
  eval::FoldResult f;
  f.methods = methods;
  r.folds.push_back(f);
  eval::Summarise(&r);
  WriteFigure4({r}, path);
}

void WriteReliabilityDiagram(const eval::Calibration& c, const std::string& path) {
  constexpr int kSize = 520, kMargin = 70;
  cv::Mat img(kSize + 40, kSize, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Rect plot(kMargin, kMargin, kSize - kMargin - 20, kSize - kMargin - 20);
  auto at = [&](double x, double y) {
    return cv::Point2d(plot.x + x * plot.width, plot.y + plot.height * (1 - y));
  };
  char buf[96];
  std::snprintf(buf, sizeof buf, "served target: reliability (ECE %.3f, %d forecasts)",
                c.all.expected_calibration_error, c.all.forecasts);
  Text(img, buf, {kMargin - 40, 30}, 0.5, 1);
  for (int i = 0; i <= 10; i += 2) {
    std::snprintf(buf, sizeof buf, "%.1f", i / 10.0);
    Text(img, buf, {static_cast<int>(at(i / 10.0, 0).x) - 10, plot.y + plot.height + 20}, 0.4);
    Text(img, buf, {plot.x - 35, static_cast<int>(at(0, i / 10.0).y) + 4}, 0.4);
    cv::line(img, at(0, i / 10.0), at(1, i / 10.0), {235, 235, 235}, 1);
  }
  Text(img, "predicted probability", {plot.x + plot.width / 2 - 80, plot.y + plot.height + 45}, 0.45);
  Text(img, "right", {10, plot.y + plot.height / 2}, 0.45);
  const int bins = static_cast<int>(c.bins.size());
  for (int b = 0; b < bins; ++b) {
    const eval::ReliabilityBin& bin = c.bins[b];
    if (bin.forecasts == 0) continue;
    const double share = static_cast<double>(bin.forecasts) / std::max(1, c.all.forecasts);
    const double lo = static_cast<double>(b) / bins, hi = static_cast<double>(b + 1) / bins;
    const double pad = 0.5 * (hi - lo) * (1 - std::sqrt(std::min(1.0, 4 * share)));
    cv::rectangle(img, at(lo + pad, 0), at(hi - pad, bin.accuracy), {220, 160, 90}, cv::FILLED);
    cv::circle(img, at(bin.mean_probability, bin.accuracy), 4, {140, 20, 120}, cv::FILLED, cv::LINE_AA);
  }
  cv::line(img, at(0, 0), at(1, 1), {0, 0, 0}, 1, cv::LINE_AA);
  cv::rectangle(img, plot, {0, 0, 0}, 1);
  if (!cv::imwrite(path, img)) throw std::runtime_error("cannot write " + path);
}

}  // namespace gazecast::tool
