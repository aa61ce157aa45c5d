# The table scene of one device: up to 8 objects.
std_msgs/Header header
string device_id
SceneObject[<=8] objects
