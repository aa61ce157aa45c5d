// Progress lines of a long evaluation on a stream: which split, which stage, elapsed time and an ETA from
// the measured seconds per training step of each stage kind (VQ-VAE, generator). Safe to share between the
// threads that train splits in parallel; the ETA then assumes the same parallelism for the rest.
#pragma once

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace gazecast::eval {

class Progress {
 public:
  // The whole run's training steps; `out` may be nullptr (quiet).
  Progress(std::FILE* out, double total_vq_steps, double total_generator_steps, int parallel_jobs = 1);

  void Line(const std::string& text) const;  // "[eval 12m03s, ETA 1h02m] text"
  void DoneVq(int steps, double seconds);
  void DoneGenerator(int steps, double seconds);
  double Elapsed() const;
  double Eta() const;  // s; negative before anything was measured

  static std::string Duration(double seconds);  // "1h02m", "3m07s", "12s"

 private:
  double EtaLocked() const;

  std::FILE* out_;
  int jobs_;
  mutable std::mutex mutex_;
  std::chrono::steady_clock::time_point start_;
  double vq_left_, gen_left_;
  double vq_steps_ = 0, vq_seconds_ = 0, gen_steps_ = 0, gen_seconds_ = 0;
};

}  // namespace gazecast::eval
