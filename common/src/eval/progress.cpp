#include "gazecast/eval/progress.hpp"

#include <algorithm>
#include <cmath>

namespace gazecast::eval {

Progress::Progress(std::FILE* out, double total_vq_steps, double total_generator_steps, int parallel_jobs)
    : out_(out),
      jobs_(std::max(1, parallel_jobs)),
      start_(std::chrono::steady_clock::now()),
      vq_left_(total_vq_steps),
      gen_left_(total_generator_steps) {}

double Progress::Elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::DoneVq(int steps, double seconds) {
  const std::lock_guard<std::mutex> lock(mutex_);
  vq_steps_ += steps, vq_seconds_ += seconds, vq_left_ = std::max(0.0, vq_left_ - steps);
}

void Progress::DoneGenerator(int steps, double seconds) {
  const std::lock_guard<std::mutex> lock(mutex_);
  gen_steps_ += steps, gen_seconds_ += seconds, gen_left_ = std::max(0.0, gen_left_ - steps);
}

double Progress::Eta() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return EtaLocked();
}

double Progress::EtaLocked() const {
  if (vq_steps_ == 0 && gen_steps_ == 0) return -1;
  // Before a generator stage was measured, a generator step is taken to cost what a VQ-VAE step does.
  const double per_vq = vq_steps_ > 0 ? vq_seconds_ / vq_steps_ : gen_seconds_ / gen_steps_;
  const double per_gen = gen_steps_ > 0 ? gen_seconds_ / gen_steps_ : per_vq;
  return (vq_left_ * per_vq + gen_left_ * per_gen) / jobs_;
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
  std::fprintf(out_, "[eval %s, ETA %s] %s\n", Duration(Elapsed()).c_str(),
               eta < 0 ? "?" : Duration(eta).c_str(), text.c_str());
  std::fflush(out_);
}

}  // namespace gazecast::eval
