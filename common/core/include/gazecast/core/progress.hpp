// Progress lines of long work on a stream: "[name 12m03s, ETA 1h02m] text". The work comes in kinds (say
// VQ-VAE and generator training steps), each with its total; the ETA uses each kind's measured seconds per
// unit (a kind not yet measured costs what the measured ones do on average). Safe to share between threads
// that do the work in parallel; the ETA then assumes that parallelism for the rest.
#pragma once

#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>

namespace gazecast {

class Progress {
 public:
  // `out` may be nullptr (quiet). `totals`: units of work of each kind.
  Progress(std::FILE* out, std::string name, std::map<std::string, double> totals, int parallel_jobs = 1);

  void Done(const std::string& kind, double units, double seconds);
  void Line(const std::string& text) const;
  double Elapsed() const;  // s since construction
  double Eta() const;      // s; negative before anything was measured
  bool Quiet() const { return out_ == nullptr; }

  static std::string Duration(double seconds);  // "1h02m", "3m07s", "12s"

 private:
  struct Kind {
    double left = 0, units = 0, seconds = 0;
  };
  double EtaLocked() const;

  std::FILE* out_;
  std::string name_;
  int jobs_;
  mutable std::mutex mutex_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::map<std::string, Kind> kinds_;
};

}  // namespace gazecast
