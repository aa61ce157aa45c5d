// Log lines that cannot flood: one line per key per interval, with the count of those held back. Safe to
// share between threads.
#pragma once

#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>

namespace gazecast::server {

class RateLimitedLog {
 public:
  explicit RateLimitedLog(double interval_s) : interval_(interval_s) {}

  void Report(const std::string& key, const std::string& message) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    Entry& e = entries_[key];
    if (e.printed && std::chrono::duration<double>(now - e.last).count() < interval_) {
      ++e.held_back;
      return;
    }
    if (e.held_back > 0)
      std::fprintf(stderr, "gazecast-server: %s (and %llu more like it)\n", message.c_str(),
                   static_cast<unsigned long long>(e.held_back));
    else
      std::fprintf(stderr, "gazecast-server: %s\n", message.c_str());
    e.printed = true;
    e.last = now;
    e.held_back = 0;
  }

 private:
  struct Entry {
    bool printed = false;
    std::chrono::steady_clock::time_point last;
    unsigned long long held_back = 0;
  };
  double interval_;
  std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};

}  // namespace gazecast::server
