# What the server knows of one device.
string device_id
string state             # "active", "stale" or "idle"
uint64 hands_accepted
uint64 hands_rejected
uint64 gaze_accepted
uint64 gaze_rejected
uint64 objects_accepted
uint64 objects_rejected
uint64 forecasts
uint64 forecasts_out_of_distribution  # of them, inputs unlike the training data
uint64 forecasts_superseded  # due, but a newer input of the device came first
float64 forecast_lag         # s, newest input's arrival to its forecast, the latest one
