// Between the in-memory types (core/trial.hpp, core/forecast.hpp) and the wire types (idl/).
#pragma once

#include <string>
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
Pose FromHandPose(const gazecast_msgs::msg::HandPose& pose);

// The hands of a message as a frame (t = the stamp, no gaze).
Frame FromHandsMessage(const gazecast_msgs::msg::Hands& message);
// Throws std::invalid_argument naming the object and what is wrong (key point count, non-finite).
std::vector<SceneObject> FromObjectsMessage(const gazecast_msgs::msg::Objects& message);

}  // namespace gazecast::dds
