# One hand-tracker frame: both hands, 21 MediaPipe joints each.
std_msgs/Header header   # stamp: frame time; frame_id: "world"
string device_id
uint32 frame_index
float64[63] left         # 21 joints x (x, y, z), MediaPipe order, m
float64[63] right
bool left_tracked
bool right_tracked
float32 left_confidence  # 0..1
float32 right_confidence
