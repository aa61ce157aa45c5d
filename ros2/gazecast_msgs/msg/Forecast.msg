# The server's forecast of both hands' motion for one device.
std_msgs/Header header   # stamp: the newest input sample used
string device_id
float64 frame_period     # s between predicted frames
uint32 input_frames      # frames seen since motion onset
HandPose[] frames        # predicted frames after the newest input
HandPose end_pose
uint8 moving_hand        # 0 left, 1 right
int32 target_object_id   # -1: none
float32 target_probability
float64 time_to_contact  # s after the newest input
string model_id
string variant
string server_id         # the server that made it (several may share the devices)
float64 server_latency   # s from the newest input's arrival to publication
bool out_of_distribution # the input is unlike the model's training data: the rules were served
