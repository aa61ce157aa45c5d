// The forecasts the server owes, computed on every core. Any idle worker takes the oldest waiting jobs whose
// devices are not being computed, so no core idles while work waits and a device's forecasts stay in order
// (one at a time, oldest first). It takes its share of them, at most `max_batch`: the runnable jobs divided
// among the idle workers, so that one job waits for no other when there is a worker for each, and a burst is
// computed in batches that share passes over the model's weights. A job still waiting when a newer one of
// its device arrives is superseded by it (the newer input holds all the older one did); at capacity the
// oldest waiting job is dropped. The caller counts both. Jobs the workers are done with are kept, their
// storage with them, for the caller's next (Spare), so that in a steady state nothing on this path allocates.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "gazecast/core/forecast.hpp"

namespace gazecast {
class ForecastMemory;
}

namespace gazecast::server {

struct ForecastCounters;

struct ForecastJob {
  std::string device;
  PredictorInput input;
  double newest_stamp = 0;  // of the newest input sample, s
  double received_at = 0;   // when it arrived, wall clock s
  // The device's, shared with its session: what the worker counts, and what its previous forecast left.
  std::shared_ptr<ForecastCounters> counters;
  std::shared_ptr<ForecastMemory> memory;
};

class ForecastWorkers {
 public:
  using Compute = std::function<void(const std::vector<ForecastJob>& batch)>;  // one job per device
  enum class Outcome { kQueued, kSupersededOne, kDroppedOldest };

  // `threads` workers (at least one), at most `capacity` waiting jobs in all, batches of 1 to `max_batch`
  // jobs; `compute` runs on a worker.
  ForecastWorkers(int threads, size_t capacity, size_t max_batch, Compute compute);
  ~ForecastWorkers();  // finishes the waiting jobs, then joins
  ForecastWorkers(const ForecastWorkers&) = delete;
  ForecastWorkers& operator=(const ForecastWorkers&) = delete;

  // A job to fill for Submit: the device's own last one that the workers are done with (its storage fits the
  // device's inputs), or a new one.
  ForecastJob Spare(const std::string& device);
  // `dropped_device` gets the device whose job a full queue dropped.
  Outcome Submit(ForecastJob job, std::string* dropped_device = nullptr);
  void WaitIdle();  // until every queued job has been computed
  size_t Waiting() const;

 private:
  void Work();
  bool Runnable(const std::string& device) const;
  // The oldest waiting jobs whose devices no worker is computing, this worker's share of them; taken.
  void TakeBatchInto(std::vector<ForecastJob>* batch);
  void Recycle(ForecastJob&& job);

  const size_t workers_;  // threads_ grows while the first workers run: they read this instead
  size_t capacity_, max_batch_;
  Compute compute_;
  mutable std::mutex mutex_;
  std::condition_variable ready_, idle_;
  std::vector<ForecastJob> waiting_;           // oldest first, one per device, at most capacity_
  std::vector<const std::string*> computing_;  // the devices of the batches being computed
  std::vector<ForecastJob> spare_;             // done with, for Spare
  size_t busy_workers_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace gazecast::server
