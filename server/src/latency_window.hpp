// Percentiles of the most recent latencies.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace gazecast::server {

class LatencyWindow {
 public:
  explicit LatencyWindow(size_t capacity = 1000) : capacity_(capacity) {}

  void Add(double seconds) {
    if (values_.size() < capacity_)
      values_.push_back(seconds);
    else
      values_[next_++ % capacity_] = seconds;
  }
  // p in [0, 1]; 0 when empty.
  double Percentile(double p) const {
    if (values_.empty()) return 0.0;
    std::vector<double> sorted = values_;
    const size_t k = std::min(sorted.size() - 1, static_cast<size_t>(p * static_cast<double>(sorted.size())));
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(k), sorted.end());
    return sorted[k];
  }
  size_t Count() const { return values_.size(); }

 private:
  size_t capacity_;
  size_t next_ = 0;
  std::vector<double> values_;
};

}  // namespace gazecast::server
