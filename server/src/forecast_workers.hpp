// The forecasts the server owes, computed on every core. Each device's jobs go to one shard (a worker thread
// of its own), so a device's forecasts stay in order; a job still waiting when a newer one of its device
// arrives is superseded by it (the newer input holds all the older one did); a shard at capacity drops its
// oldest waiting job. The caller counts both.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "gazecast/core/forecast.hpp"

namespace gazecast::server {

struct ForecastJob {
  std::string device;
  PredictorInput input;
  double newest_stamp = 0;  // of the newest input sample, s
  double received_at = 0;   // when it arrived, wall clock s
};

class ForecastWorkers {
 public:
  using Compute = std::function<void(const ForecastJob&)>;
  enum class Outcome { kQueued, kSupersededOne, kDroppedOldest };

  // `threads` workers (at least one), at most `capacity` waiting jobs each; `compute` runs on a worker.
  ForecastWorkers(int threads, size_t capacity, Compute compute);
  ~ForecastWorkers();  // finishes the waiting jobs, then joins
  ForecastWorkers(const ForecastWorkers&) = delete;
  ForecastWorkers& operator=(const ForecastWorkers&) = delete;

  // `dropped_device` gets the device whose job a full shard dropped.
  Outcome Submit(ForecastJob job, std::string* dropped_device = nullptr);
  void WaitIdle();  // until every queued job has been computed
  size_t Waiting() const;

 private:
  struct Shard {
    mutable std::mutex mutex;
    std::condition_variable ready, idle;
    std::deque<std::string> order;                         // devices with a waiting job, oldest first
    std::unordered_map<std::string, ForecastJob> waiting;  // by device
    bool busy = false, stopping = false;
    std::thread thread;
  };
  void Work(Shard* shard);
  Shard& ShardOf(const std::string& device);

  size_t capacity_;
  Compute compute_;
  std::vector<std::unique_ptr<Shard>> shards_;
};

}  // namespace gazecast::server
