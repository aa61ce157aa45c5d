#include "gazecast/core/progress.hpp"

#include <algorithm>
#include <cmath>

namespace gazecast {

Progress::Progress(std::FILE* out, std::string name, std::map<std::string, double> totals, int parallel_jobs)
    : out_(out), name_(std::move(name)), jobs_(std::max(1, parallel_jobs)) {
  for (const auto& [kind, total] : totals) kinds_[kind].left = total;
}

double Progress::Elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::Done(const std::string& kind, double units, double seconds) {
  const std::lock_guard<std::mutex> lock(mutex_);
  Kind& k = kinds_[kind];
  k.units += units, k.seconds += seconds, k.left = std::max(0.0, k.left - units);
}

double Progress::Eta() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return EtaLocked();
}

double Progress::EtaLocked() const {
  double measured_rate = 0;
  int measured = 0;
  for (const auto& [name, k] : kinds_)
    if (k.units > 0) measured_rate += k.seconds / k.units, ++measured;
  if (measured == 0) return -1;
  const double fallback = measured_rate / measured;
  double seconds = 0;
  for (const auto& [name, k] : kinds_) seconds += k.left * (k.units > 0 ? k.seconds / k.units : fallback);
  return seconds / jobs_;
}

std::string Progress::Duration(double s) {
  char buf[32];
  const long t = std::lround(std::max(0.0, s));
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, t / 60 % 60);
  else if (t >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

void Progress::Line(const std::string& text) const {
  if (!out_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  const double eta = EtaLocked();
  std::fprintf(out_, "[%s %s, ETA %s] %s\n", name_.c_str(), Duration(Elapsed()).c_str(),
               eta < 0 ? "?" : Duration(eta).c_str(), text.c_str());
  std::fflush(out_);
}

}  // namespace gazecast
