#include "forecast_workers.hpp"

#include <algorithm>

namespace gazecast::server {

ForecastWorkers::ForecastWorkers(int threads, size_t capacity, Compute compute)
    : capacity_(std::max<size_t>(1, capacity)), compute_(std::move(compute)) {
  for (int i = 0; i < std::max(1, threads); ++i) threads_.emplace_back([this] { Work(); });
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

std::deque<std::string>::iterator ForecastWorkers::NextRunnable() {
  return std::find_if(order_.begin(), order_.end(),
                      [this](const std::string& device) { return computing_.count(device) == 0; });
}

void ForecastWorkers::Work() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    auto next = order_.end();
    ready_.wait(lock, [&] {
      next = NextRunnable();
      return next != order_.end() || (stopping_ && order_.empty());
    });
    if (next == order_.end()) return;  // stopping, nothing left
    const std::string device = *next;
    order_.erase(next);
    auto it = waiting_.find(device);
    ForecastJob job = std::move(it->second);
    waiting_.erase(it);
    computing_.insert(device);
    lock.unlock();
    compute_(job);
    lock.lock();
    computing_.erase(device);
    if (stopping_) ready_.notify_all();  // workers waiting for the last jobs to end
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
