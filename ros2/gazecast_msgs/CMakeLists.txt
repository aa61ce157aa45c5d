# A ROS 2 message package with the same definitions as ../../idl/gazecast_msgs (tests/test_msg_idl_agreement.cpp
# checks them field by field). Copy or link this folder into a ROS 2 workspace's src/ and colcon build it.
cmake_minimum_required(VERSION 3.8)
project(gazecast_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/SceneObject.msg"
  "msg/HandPose.msg"
  "msg/DeviceStatus.msg"
  "msg/RejectionCount.msg"
  "msg/Gaze.msg"
  "msg/Hands.msg"
  "msg/Objects.msg"
  "msg/Forecast.msg"
  "msg/Status.msg"
  "msg/Assist.msg"
  DEPENDENCIES std_msgs
)

ament_package()
