#include "forecast_workers.hpp"

#include <algorithm>

namespace gazecast::server {

ForecastWorkers::ForecastWorkers(int threads, size_t capacity, size_t max_batch, Compute compute)
    : workers_(static_cast<size_t>(std::max(1, threads))),
      capacity_(std::max<size_t>(1, capacity)),
      max_batch_(std::max<size_t>(1, max_batch)),
      compute_(std::move(compute)) {
  for (size_t i = 0; i < workers_; ++i) threads_.emplace_back([this] { Work(); });
}

ForecastWorkers::~ForecastWorkers() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  ready_.notify_all();
  for (auto& thread : threads_) thread.join();
}

ForecastWorkers::Outcome ForecastWorkers::Submit(ForecastJob job, std::string* dropped_device) {
  Outcome outcome = Outcome::kQueued;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = waiting_.find(job.device);
    if (it != waiting_.end()) {
      it->second = std::move(job);
      outcome = Outcome::kSupersededOne;
    } else {
      if (order_.size() >= capacity_) {
        if (dropped_device) *dropped_device = order_.front();
        waiting_.erase(order_.front());
        order_.pop_front();
        outcome = Outcome::kDroppedOldest;
      }
      order_.push_back(job.device);
      waiting_.emplace(job.device, std::move(job));
    }
  }
  if (outcome != Outcome::kSupersededOne) ready_.notify_one();
  return outcome;
}

std::vector<ForecastJob> ForecastWorkers::TakeBatch() {
  const auto runnable = [this](const std::string& device) { return computing_.count(device) == 0; };
  const size_t idle_workers = std::max<size_t>(1, workers_ - busy_workers_);  // this one at least
  const auto share =
      (static_cast<size_t>(std::count_if(order_.begin(), order_.end(), runnable)) + idle_workers - 1) /
      idle_workers;
  std::vector<ForecastJob> batch;
  for (auto it = order_.begin(); it != order_.end() && batch.size() < std::min(max_batch_, share);) {
    if (!runnable(*it)) {
      ++it;
      continue;
    }
    auto job = waiting_.find(*it);
    batch.push_back(std::move(job->second));
    waiting_.erase(job);
    it = order_.erase(it);
  }
  for (const ForecastJob& job : batch) computing_.insert(job.device);
  return batch;
}

void ForecastWorkers::Work() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    std::vector<ForecastJob> batch;
    ready_.wait(lock, [&] {
      batch = TakeBatch();
      return !batch.empty() || (stopping_ && order_.empty());
    });
    if (batch.empty()) return;  // stopping, nothing left
    ++busy_workers_;
    lock.unlock();
    compute_(batch);
    lock.lock();
    --busy_workers_;
    for (const ForecastJob& job : batch) computing_.erase(job.device);
    if (!order_.empty() || stopping_) ready_.notify_all();  // jobs of those devices may be waiting
    if (order_.empty() && computing_.empty()) idle_.notify_all();
  }
}

void ForecastWorkers::WaitIdle() {
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [this] { return order_.empty() && computing_.empty(); });
}

size_t ForecastWorkers::Waiting() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return order_.size();
}

}  // namespace gazecast::server
