// Between the in-memory types (core/trial.hpp, core/forecast.hpp) and the wire types (idl/).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "gazecast/core/forecast.hpp"
#include "gazecast/core/trial.hpp"
#include "gazecast_msgs/msg/Assist.h"
#include "gazecast_msgs/msg/Forecast.h"
#include "gazecast_msgs/msg/Gaze.h"
#include "gazecast_msgs/msg/Hands.h"
#include "gazecast_msgs/msg/Objects.h"
#include "gazecast_msgs/msg/Status.h"

namespace gazecast::dds {

builtin_interfaces::msg::Time ToStamp(double seconds);
double FromStamp(const builtin_interfaces::msg::Time& stamp);
double WallClockSeconds();  // seconds since the Unix epoch

std_msgs::msg::Header MakeHeader(double stamp_seconds);

gazecast_msgs::msg::Hands ToHandsMessage(const Frame& frame, const std::string& device, uint32_t frame_index,
                                         double stamp);
gazecast_msgs::msg::Gaze ToGazeMessage(const Frame& frame, const std::string& device, double stamp);
gazecast_msgs::msg::Objects ToObjectsMessage(const std::vector<SceneObject>& objects,
                                             const std::string& device, double stamp);
gazecast_msgs::msg::HandPose ToHandPose(const Pose& pose);
void ToHandPoseInto(const Pose& pose, gazecast_msgs::msg::HandPose* p);

// What a Forecast message says besides the forecast: its device and input, and what made it.
struct ForecastLabels {
  std::string_view device_id;
  double newest_stamp = 0;  // of the newest input sample, s
  double frame_period = 0;  // s
  uint32_t input_frames = 0;
  std::string_view model_id, variant, server_id;
};
// The message of `forecast`, all but its server_latency (stamped at the write), into `m`: frames and strings
// are written over what it held, so a message kept from one forecast to the next allocates nothing once it
// has held as many frames and as long strings.
void ToForecastMessageInto(const Forecast& forecast, const ForecastLabels& labels,
                           gazecast_msgs::msg::Forecast* m);
Pose FromHandPose(const gazecast_msgs::msg::HandPose& pose);

// The hands of a message as a frame (t = the stamp, no gaze).
Frame FromHandsMessage(const gazecast_msgs::msg::Hands& message);
// Throws std::invalid_argument naming the object and what is wrong (key point count, non-finite).
std::vector<SceneObject> FromObjectsMessage(const gazecast_msgs::msg::Objects& message);

}  // namespace gazecast::dds
