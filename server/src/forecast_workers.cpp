#include "forecast_workers.hpp"

#include <algorithm>

namespace gazecast::server {

ForecastWorkers::ForecastWorkers(int threads, size_t capacity, size_t max_batch, Compute compute)
    : workers_(static_cast<size_t>(std::max(1, threads))),
      capacity_(std::max<size_t>(1, capacity)),
      max_batch_(std::max<size_t>(1, max_batch)),
      compute_(std::move(compute)) {
  computing_.reserve(workers_ * max_batch_);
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

ForecastJob ForecastWorkers::Spare(const std::string& device) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto own = std::find_if(spare_.rbegin(), spare_.rend(),
                          [&](const ForecastJob& spare) { return spare.device == device; });
  if (own == spare_.rend()) return {};  // another device's storage would be reshaped to this one's scene
  if (own != spare_.rbegin()) std::swap(*own, spare_.back());
  ForecastJob job = std::move(spare_.back());
  spare_.pop_back();
  return job;
}

void ForecastWorkers::Recycle(ForecastJob&& job) {
  job.counters.reset();  // the device may be gone; its memory is not the next job's
  job.memory.reset();
  // As many as the queue may hold and the workers compute, grown as they come; the oldest (of devices
  // gone, most likely) make room.
  if (spare_.size() >= capacity_ + workers_ * max_batch_) spare_.erase(spare_.begin());
  spare_.push_back(std::move(job));
}

ForecastWorkers::Outcome ForecastWorkers::Submit(ForecastJob job, std::string* dropped_device) {
  Outcome outcome = Outcome::kQueued;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = std::find_if(waiting_.begin(), waiting_.end(),
                           [&](const ForecastJob& waiting) { return waiting.device == job.device; });
    if (it != waiting_.end()) {
      std::swap(*it, job);  // the newer input takes the older one's place
      Recycle(std::move(job));
      outcome = Outcome::kSupersededOne;
    } else {
      if (waiting_.size() >= capacity_) {
        if (dropped_device) *dropped_device = waiting_.front().device;
        Recycle(std::move(waiting_.front()));
        waiting_.erase(waiting_.begin());
        outcome = Outcome::kDroppedOldest;
      }
      waiting_.push_back(std::move(job));
    }
  }
  if (outcome != Outcome::kSupersededOne) ready_.notify_one();
  return outcome;
}

bool ForecastWorkers::Runnable(const std::string& device) const {
  return std::none_of(computing_.begin(), computing_.end(),
                      [&](const std::string* computed) { return *computed == device; });
}

void ForecastWorkers::TakeBatchInto(std::vector<ForecastJob>* batch) {
  const size_t idle_workers = std::max<size_t>(1, workers_ - busy_workers_);  // this one at least
  const auto runnable = static_cast<size_t>(std::count_if(
      waiting_.begin(), waiting_.end(), [this](const ForecastJob& j) { return Runnable(j.device); }));
  const size_t take = std::min(max_batch_, (runnable + idle_workers - 1) / idle_workers);
  size_t kept = 0;
  for (size_t i = 0; i < waiting_.size(); ++i) {
    if (batch->size() < take && Runnable(waiting_[i].device)) {
      batch->push_back(std::move(waiting_[i]));
    } else {
      if (kept != i) waiting_[kept] = std::move(waiting_[i]);
      ++kept;
    }
  }
  waiting_.erase(waiting_.begin() + static_cast<std::ptrdiff_t>(kept), waiting_.end());
  for (const ForecastJob& job : *batch) computing_.push_back(&job.device);
}

void ForecastWorkers::Work() {
  std::vector<ForecastJob> batch;  // reserved: computing_ points into it
  batch.reserve(max_batch_);
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    ready_.wait(lock, [&] {
      TakeBatchInto(&batch);
      return !batch.empty() || (stopping_ && waiting_.empty());
    });
    if (batch.empty()) return;  // stopping, nothing left
    ++busy_workers_;
    lock.unlock();
    compute_(batch);
    lock.lock();
    --busy_workers_;
    for (ForecastJob& job : batch) {
      computing_.erase(std::find(computing_.begin(), computing_.end(), &job.device));
      Recycle(std::move(job));
    }
    batch.clear();
    if (!waiting_.empty() || stopping_) ready_.notify_all();  // jobs of those devices may be waiting
    if (waiting_.empty() && computing_.empty()) idle_.notify_all();
  }
}

void ForecastWorkers::WaitIdle() {
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [this] { return waiting_.empty() && computing_.empty(); });
}

size_t ForecastWorkers::Waiting() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return waiting_.size();
}

}  // namespace gazecast::server
