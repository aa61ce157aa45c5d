# How many samples the server rejected for one reason.
string reason  # a stable name: "non_finite", "unknown_frame_id", "time_backwards", ... (docs/service.md)
uint64 count
