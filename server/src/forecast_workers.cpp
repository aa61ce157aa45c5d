#include "forecast_workers.hpp"

#include <algorithm>

namespace gazecast::server {

ForecastWorkers::ForecastWorkers(int threads, size_t capacity, Compute compute)
    : capacity_(std::max<size_t>(1, capacity)), compute_(std::move(compute)) {
  for (int i = 0; i < std::max(1, threads); ++i) shards_.push_back(std::make_unique<Shard>());
  for (auto& shard : shards_) shard->thread = std::thread([this, s = shard.get()] { Work(s); });
}

ForecastWorkers::~ForecastWorkers() {
  for (auto& shard : shards_) {
    {
      std::lock_guard<std::mutex> lock(shard->mutex);
      shard->stopping = true;
    }
    shard->ready.notify_all();
  }
  for (auto& shard : shards_) shard->thread.join();
}

ForecastWorkers::Shard& ForecastWorkers::ShardOf(const std::string& device) {
  return *shards_[std::hash<std::string>{}(device) % shards_.size()];
}

ForecastWorkers::Outcome ForecastWorkers::Submit(ForecastJob job, std::string* dropped_device) {
  Shard& shard = ShardOf(job.device);
  Outcome outcome = Outcome::kQueued;
  {
    std::lock_guard<std::mutex> lock(shard.mutex);
    auto it = shard.waiting.find(job.device);
    if (it != shard.waiting.end()) {
      it->second = std::move(job);
      outcome = Outcome::kSupersededOne;
    } else {
      if (shard.order.size() >= capacity_) {
        if (dropped_device) *dropped_device = shard.order.front();
        shard.waiting.erase(shard.order.front());
        shard.order.pop_front();
        outcome = Outcome::kDroppedOldest;
      }
      shard.order.push_back(job.device);
      shard.waiting.emplace(job.device, std::move(job));
    }
  }
  shard.ready.notify_one();
  return outcome;
}

void ForecastWorkers::Work(Shard* shard) {
  std::unique_lock<std::mutex> lock(shard->mutex);
  while (true) {
    shard->ready.wait(lock, [shard] { return shard->stopping || !shard->order.empty(); });
    if (shard->order.empty()) return;  // stopping, nothing left
    ForecastJob job = std::move(shard->waiting.at(shard->order.front()));
    shard->waiting.erase(shard->order.front());
    shard->order.pop_front();
    shard->busy = true;
    lock.unlock();
    compute_(job);
    lock.lock();
    shard->busy = false;
    if (shard->order.empty()) shard->idle.notify_all();
  }
}

void ForecastWorkers::WaitIdle() {
  for (auto& shard : shards_) {
    std::unique_lock<std::mutex> lock(shard->mutex);
    shard->idle.wait(lock, [&] { return shard->order.empty() && !shard->busy; });
  }
}

size_t ForecastWorkers::Waiting() const {
  size_t n = 0;
  for (const auto& shard : shards_) {
    std::lock_guard<std::mutex> lock(shard->mutex);
    n += shard->order.size();
  }
  return n;
}

}  // namespace gazecast::server
