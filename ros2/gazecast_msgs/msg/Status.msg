# The prediction server's health, published periodically.
std_msgs/Header header
string server_id
string model_id
string variant
DeviceStatus[] devices
uint64 forecasts_published
uint64 forecasts_due         # owed by this server: published + superseded + dropped + failed
uint64 forecasts_superseded  # a newer input of the same device came before it was computed
uint64 forecasts_dropped     # the forecast queue was full
uint64 samples_dropped       # the sample queue was full
string[] live_servers        # the servers sharing the devices, this one included
uint64 samples_rejected  # all devices, all topics, including unknown frame ids
RejectionCount[] rejections  # samples_rejected by reason (non-zero ones)
float64 latency_p50      # s, server latency over the recent forecasts
float64 latency_p90
float64 latency_p99
