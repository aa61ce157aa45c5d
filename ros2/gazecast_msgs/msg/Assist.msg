# The robot assist client's decision for one device.
std_msgs/Header header   # stamp: the forecast's stamp
string device_id
int32 target_object_id   # -1: none
string target_label
bool will_enter_zone     # the predicted hand enters the target zone
float64 time_to_contact  # s
float32 confidence
