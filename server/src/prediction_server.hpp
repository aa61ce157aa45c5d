// The prediction server: subscribes gaze, hands and objects, keeps a session per device, and publishes
// forecasts and status. DDS callbacks only queue samples (a bounded queue; what overflows is counted); the
// ingest thread checks them, updates the sessions and hands every forecast that falls due to the forecast
// workers (all cores, forecast_workers.hpp), which compute and publish it. Several servers on one domain
// share the devices (peer_directory.hpp): each forecasts only those it owns, yet keeps every device's
// session, so that it can take a device over at once.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <variant>

#include "device_session.hpp"
#include "forecast_workers.hpp"
#include "gazecast/dds/endpoints.hpp"
#include "gazecast/predict/predictor.hpp"
#include "gazecast_msgs/msg/ForecastPubSubTypes.h"
#include "gazecast_msgs/msg/GazePubSubTypes.h"
#include "gazecast_msgs/msg/HandsPubSubTypes.h"
#include "gazecast_msgs/msg/ObjectsPubSubTypes.h"
#include "gazecast_msgs/msg/StatusPubSubTypes.h"
#include "latency_window.hpp"
#include "peer_directory.hpp"
#include "rate_limited_log.hpp"
#include "rejection.hpp"
#include "server_config.hpp"

namespace gazecast::server {

struct ServerTotals {
  uint64_t accepted = 0, rejected = 0, clock_jumps = 0, samples_dropped = 0;
  uint64_t forecasts_due = 0, forecasts = 0, superseded = 0, forecasts_dropped = 0, handed_over = 0;
  ReasonCounts rejections{};  // rejected, by reason
};

class PredictionServer {
 public:
  PredictionServer(const ServerConfig& config, std::unique_ptr<Predictor> predictor,
                   const dds::DdsOptions& dds);
  ~PredictionServer();

  // Processes samples and publishes until `stop` becomes true; then publishes a last status.
  void Run(const std::atomic<bool>& stop);
  ServerTotals Totals() const;

 private:
  using Sample =
      std::variant<gazecast_msgs::msg::Hands, gazecast_msgs::msg::Gaze, gazecast_msgs::msg::Objects>;
  struct Arrival {
    Sample sample;
    double received_at;
  };

  void Enqueue(Sample sample);
  void Process(const Arrival& a);
  void ProcessHands(const gazecast_msgs::msg::Hands& m, double received_at);
  void ProcessGaze(const gazecast_msgs::msg::Gaze& m);
  void ProcessObjects(const gazecast_msgs::msg::Objects& m);
  void SubmitForecast(DeviceSession& session);
  void ComputeForecasts(const std::vector<ForecastJob>& batch);
  void PublishForecast(const ForecastJob& job, const Forecast& forecast);
  void PublishStatus(double now);
  DeviceSession* SessionFor(const std::string& device, const char* topic_name);
  void Reject(const std::string& device, const char* topic_name, const Rejection& why);

  ServerConfig config_;
  std::unique_ptr<Predictor> predictor_;
  const std::string model_id_, variant_;  // the predictor's, as messages name them
  dds::DdsParticipant participant_;
  dds::TopicWriter<gazecast_msgs::msg::ForecastPubSubType> forecast_writer_;
  std::mutex forecast_write_mutex_;  // the workers' forecasts stamped in the order they are written
  dds::TopicWriter<gazecast_msgs::msg::StatusPubSubType> status_writer_;
  PeerDirectory peers_;

  std::mutex queue_mutex_;
  std::condition_variable queue_ready_;
  std::deque<Arrival> queue_;

  std::map<std::string, std::unique_ptr<DeviceSession>> sessions_;  // the ingest thread's alone
  mutable std::mutex latency_mutex_;
  LatencyWindow latency_;
  RateLimitedLog log_;
  mutable std::mutex totals_mutex_;
  ServerTotals totals_;

  std::unique_ptr<ForecastWorkers> workers_;
  // Readers last: their callbacks may fire as soon as they exist.
  std::unique_ptr<dds::TopicReader<gazecast_msgs::msg::StatusPubSubType>> status_reader_;
  std::unique_ptr<dds::TopicReader<gazecast_msgs::msg::HandsPubSubType>> hands_reader_;
  std::unique_ptr<dds::TopicReader<gazecast_msgs::msg::GazePubSubType>> gaze_reader_;
  std::unique_ptr<dds::TopicReader<gazecast_msgs::msg::ObjectsPubSubType>> objects_reader_;
};

}  // namespace gazecast::server
