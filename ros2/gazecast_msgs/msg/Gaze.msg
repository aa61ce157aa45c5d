# One eye-gaze sample from a pair of eye-tracking glasses.
std_msgs/Header header   # stamp: sample time; frame_id: "world"
string device_id
float64[3] fixation      # 3D fixation point in the world frame, m
bool valid               # false during blinks and tracker loss
float32 confidence       # 0..1
