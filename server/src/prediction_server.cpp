#include "prediction_server.hpp"

#include <chrono>

#include "gazecast/core/printable.hpp"
#include "gazecast/dds/convert.hpp"
#include "gazecast/dds/topics.hpp"
#include "sample_checks.hpp"

namespace gazecast::server {

PredictionServer::PredictionServer(const ServerConfig& config, std::unique_ptr<Predictor> predictor,
                                   const dds::DdsOptions& dds)
    : config_(config),
      predictor_(std::move(predictor)),
      model_id_(predictor_->ModelId()),
      variant_(predictor_->Variant()),
      participant_(dds),
      forecast_writer_(participant_, topic::kForecast, "forecast_writer"),
      status_writer_(participant_, topic::kStatus, "status_writer"),
      peers_(config.server_id, config.peer_lease_s, std::min(config.peer_lease_s, 2 * config.status_period_s),
             dds::WallClockSeconds()),
      log_(config.log_interval_s) {
  const int threads = config.forecast_threads > 0 ? config.forecast_threads
                                                  : std::max(1u, std::thread::hardware_concurrency());
  workers_ = std::make_unique<ForecastWorkers>(
      threads, static_cast<size_t>(config.max_waiting_forecasts),
      static_cast<size_t>(config.max_forecast_batch),
      [this](const std::vector<ForecastJob>& batch) { ComputeForecasts(batch); });
  status_reader_ = std::make_unique<dds::TopicReader<gazecast_msgs::msg::StatusPubSubType>>(
      participant_, topic::kStatus, "status_reader",
      [this](const auto& m, const auto&) { peers_.Heard(m.server_id(), dds::WallClockSeconds()); });
  hands_reader_ = std::make_unique<dds::TopicReader<gazecast_msgs::msg::HandsPubSubType>>(
      participant_, topic::kHands, "hands_reader", [this](const auto& m, const auto&) { Enqueue(m); });
  gaze_reader_ = std::make_unique<dds::TopicReader<gazecast_msgs::msg::GazePubSubType>>(
      participant_, topic::kGaze, "gaze_reader", [this](const auto& m, const auto&) { Enqueue(m); });
  objects_reader_ = std::make_unique<dds::TopicReader<gazecast_msgs::msg::ObjectsPubSubType>>(
      participant_, topic::kObjects, "objects_reader", [this](const auto& m, const auto&) { Enqueue(m); });
}

PredictionServer::~PredictionServer() {
  hands_reader_.reset();
  gaze_reader_.reset();
  objects_reader_.reset();
  status_reader_.reset();
  workers_.reset();  // finishes what it holds, while the writers still exist
}

void PredictionServer::Enqueue(Sample sample) {
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    if (static_cast<int>(queue_.size()) >= config_.max_queued_samples) {
      std::lock_guard<std::mutex> totals(totals_mutex_);
      ++totals_.samples_dropped;
      return;
    }
    queue_.push_back({std::move(sample), dds::WallClockSeconds()});
  }
  queue_ready_.notify_one();
}

void PredictionServer::Run(const std::atomic<bool>& stop) {
  double next_status = 0.0;
  while (!stop) {
    std::deque<Arrival> batch;
    {
      std::unique_lock<std::mutex> lock(queue_mutex_);
      queue_ready_.wait_for(lock, std::chrono::milliseconds(50), [this] { return !queue_.empty(); });
      batch.swap(queue_);
    }
    for (const auto& a : batch) Process(a);
    const double now = dds::WallClockSeconds();
    for (auto& [id, session] : sessions_) session->CheckStale(now);
    if (now >= next_status) {
      PublishStatus(now);
      next_status = now + config_.status_period_s;
    }
  }
  std::deque<Arrival> rest;
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    rest.swap(queue_);
  }
  for (const auto& a : rest) Process(a);
  workers_->WaitIdle();
  PublishStatus(dds::WallClockSeconds());
  status_writer_.WaitForAcknowledgments(1.0);
  forecast_writer_.WaitForAcknowledgments(1.0);
}

void PredictionServer::Process(const Arrival& a) {
  if (auto* hands = std::get_if<gazecast_msgs::msg::Hands>(&a.sample))
    ProcessHands(*hands, a.received_at);
  else if (auto* gaze = std::get_if<gazecast_msgs::msg::Gaze>(&a.sample))
    ProcessGaze(*gaze);
  else
    ProcessObjects(std::get<gazecast_msgs::msg::Objects>(a.sample));
}

void PredictionServer::Reject(const std::string& device, const char* topic_name, const Rejection& why) {
  {
    std::lock_guard<std::mutex> lock(totals_mutex_);
    ++totals_.rejected;
    ++totals_.rejections[static_cast<int>(why.reason)];
  }
  log_.Report(std::string(topic_name) + "/" + Name(why.reason),
              "rejected " + std::string(topic_name) + " sample from '" + Printable(device) + "' (" +
                  Name(why.reason) + "): " + why.detail);
}

DeviceSession* PredictionServer::SessionFor(const std::string& device, const char* topic_name) {
  auto it = sessions_.find(device);
  if (it != sessions_.end()) return it->second.get();
  if (static_cast<int>(sessions_.size()) >= config_.max_devices) {
    Reject(device, topic_name,
           {Reason::kTooManyDevices,
            "too many devices (max_devices " + std::to_string(config_.max_devices) + ")"});
    return nullptr;
  }
  auto& slot = sessions_[device];
  slot = std::make_unique<DeviceSession>(device, config_, predictor_->NewMemory());
  return slot.get();
}

void PredictionServer::ProcessHands(const gazecast_msgs::msg::Hands& m, double received_at) {
  if (auto why = CheckHands(m, config_)) {
    if (auto it = sessions_.find(m.device_id()); it != sessions_.end()) ++it->second->hands.rejected;
    return Reject(m.device_id(), "hands", *why);
  }
  DeviceSession* session = SessionFor(m.device_id(), "hands");
  if (!session) return;
  const Frame frame = dds::FromHandsMessage(m);
  const StampCheck stamp = session->CheckHandsStamp(frame.t);
  if (stamp == StampCheck::kBackwards) {
    ++session->hands.rejected;
    return Reject(m.device_id(), "hands",
                  {Reason::kTimeBackwards, "time went backwards (stamp " + std::to_string(frame.t) + ")"});
  }
  if (stamp == StampCheck::kJumpRestart) {
    std::lock_guard<std::mutex> lock(totals_mutex_);
    ++totals_.clock_jumps;
    log_.Report("jump/" + m.device_id(),
                "clock of '" + Printable(m.device_id()) + "' jumped; its reach starts over");
  }
  ++session->hands.accepted;
  {
    std::lock_guard<std::mutex> lock(totals_mutex_);
    ++totals_.accepted;
  }
  if (session->AddHands(frame, received_at)) SubmitForecast(*session);
}

void PredictionServer::ProcessGaze(const gazecast_msgs::msg::Gaze& m) {
  if (auto why = CheckGaze(m, config_)) {
    if (auto it = sessions_.find(m.device_id()); it != sessions_.end()) ++it->second->gaze.rejected;
    return Reject(m.device_id(), "gaze", *why);
  }
  DeviceSession* session = SessionFor(m.device_id(), "gaze");
  if (!session) return;
  const double t = dds::FromStamp(m.header().stamp());
  if (session->CheckGazeStamp(t) == StampCheck::kBackwards) {
    ++session->gaze.rejected;
    return Reject(m.device_id(), "gaze",
                  {Reason::kTimeBackwards, "time went backwards (stamp " + std::to_string(t) + ")"});
  }
  session->AddGaze({t, Eigen::Vector3d(m.fixation()[0], m.fixation()[1], m.fixation()[2]), m.valid()});
  ++session->gaze.accepted;
  std::lock_guard<std::mutex> lock(totals_mutex_);
  ++totals_.accepted;
}

void PredictionServer::ProcessObjects(const gazecast_msgs::msg::Objects& m) {
  if (auto why = CheckObjects(m, config_)) {
    if (auto it = sessions_.find(m.device_id()); it != sessions_.end()) ++it->second->objects.rejected;
    return Reject(m.device_id(), "objects", *why);
  }
  DeviceSession* session = SessionFor(m.device_id(), "objects");
  if (!session) return;
  session->SetObjects(dds::FromObjectsMessage(m));
  ++session->objects.accepted;
  std::lock_guard<std::mutex> lock(totals_mutex_);
  ++totals_.accepted;
}

void PredictionServer::SubmitForecast(DeviceSession& session) {
  if (!peers_.Owns(session.Id(), dds::WallClockSeconds())) {
    std::lock_guard<std::mutex> lock(totals_mutex_);
    ++totals_.handed_over;
    return;
  }
  ForecastCounters& c = *session.counters;
  ++c.due;
  ForecastJob job = workers_->Spare(session.Id());
  session.BuildJobInto(&job);
  std::string dropped;
  const ForecastWorkers::Outcome outcome = workers_->Submit(std::move(job), &dropped);
  std::lock_guard<std::mutex> lock(totals_mutex_);
  ++totals_.forecasts_due;
  if (outcome == ForecastWorkers::Outcome::kSupersededOne) {
    ++c.superseded;
    ++totals_.superseded;
  } else if (outcome == ForecastWorkers::Outcome::kDroppedOldest) {
    ++sessions_.at(dropped)->counters->dropped;
    ++totals_.forecasts_dropped;
  }
}

void PredictionServer::ComputeForecasts(const std::vector<ForecastJob>& batch) {
  thread_local std::vector<const ForecastJob*> computed;  // the worker's, kept for its next batch
  thread_local std::vector<ForecastRequest> requests;
  computed.clear();
  requests.clear();
  for (const ForecastJob& job : batch) {
    if (static_cast<int>(job.input.frames.size()) < predictor_->MinInputFramesAt(job.input.frame_rate))
      continue;
    computed.push_back(&job);
    requests.push_back({&job.input, job.memory.get()});
  }
  predictor_->PredictEach(requests, [&](size_t i, const ForecastResult& result) {
    const ForecastJob& job = *computed[i];
    if (result.error.empty()) return PublishForecast(job, result.forecast);
    ++job.counters->failed;
    log_.Report("predict", "forecast for '" + Printable(job.device) + "' failed: " + result.error);
  });
}

void PredictionServer::PublishForecast(const ForecastJob& job, const Forecast& forecast) {
  ForecastCounters* counters = job.counters.get();
  thread_local gazecast_msgs::msg::Forecast m;  // the worker's, kept for its next forecast; written over
  dds::ToForecastMessageInto(
      forecast,
      {job.device, job.newest_stamp, 1.0 / config_.frame_rate, static_cast<uint32_t>(job.input.frames.size()),
       model_id_, variant_, config_.server_id},
      &m);
  double latency;
  bool written;
  {
    std::lock_guard<std::mutex> lock(forecast_write_mutex_);
    const double written_at = dds::WallClockSeconds();
    latency = written_at - job.received_at;
    m.server_latency(latency);
    written = forecast_writer_.WriteStamped(m, written_at);
  }
  if (!written) {  // e.g. the history stayed full for the writer's max_blocking_time
    ++counters->failed;
    log_.Report("publish",
                "forecast for '" + Printable(job.device) + "' was not written: the writer refused it");
    return;
  }
  ++counters->published;
  counters->out_of_distribution += forecast.out_of_distribution ? 1 : 0;
  counters->last_lag = latency;
  {
    std::lock_guard<std::mutex> lock(latency_mutex_);
    latency_.Add(latency);
  }
  std::lock_guard<std::mutex> lock(totals_mutex_);
  ++totals_.forecasts;
}

void PredictionServer::PublishStatus(double now) {
  gazecast_msgs::msg::Status m;
  m.header(dds::MakeHeader(now));
  m.server_id(config_.server_id);
  m.model_id(model_id_);
  m.variant(variant_);
  for (const auto& [id, s] : sessions_) {
    gazecast_msgs::msg::DeviceStatus d;
    d.device_id(id);
    d.state(s->Stale(now) ? "stale" : (s->Reaching() ? "active" : "idle"));
    d.hands_accepted(s->hands.accepted);
    d.hands_rejected(s->hands.rejected);
    d.gaze_accepted(s->gaze.accepted);
    d.gaze_rejected(s->gaze.rejected);
    d.objects_accepted(s->objects.accepted);
    d.objects_rejected(s->objects.rejected);
    const ForecastCounters& c = *s->counters;
    d.forecasts(c.published);
    d.forecasts_out_of_distribution(c.out_of_distribution);
    d.forecasts_superseded(c.superseded);
    d.forecast_lag(c.last_lag);
    m.devices().push_back(d);
  }
  const ServerTotals totals = Totals();
  m.forecasts_published(totals.forecasts);
  m.forecasts_due(totals.forecasts_due);
  m.forecasts_superseded(totals.superseded);
  m.forecasts_dropped(totals.forecasts_dropped);
  m.samples_dropped(totals.samples_dropped);
  m.live_servers(peers_.Live(now));
  m.samples_rejected(totals.rejected);
  for (int r = 0; r < kReasonCount; ++r) {
    if (totals.rejections[r] == 0) continue;
    gazecast_msgs::msg::RejectionCount count;
    count.reason(Name(static_cast<Reason>(r)));
    count.count(totals.rejections[r]);
    m.rejections().push_back(count);
  }
  {
    std::lock_guard<std::mutex> lock(latency_mutex_);
    m.latency_p50(latency_.Percentile(0.50));
    m.latency_p90(latency_.Percentile(0.90));
    m.latency_p99(latency_.Percentile(0.99));
  }
  status_writer_.Write(m);
}

ServerTotals PredictionServer::Totals() const {
  std::lock_guard<std::mutex> lock(totals_mutex_);
  return totals_;
}

}  // namespace gazecast::server
