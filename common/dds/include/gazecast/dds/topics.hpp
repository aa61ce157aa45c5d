// Topic names of the wire contract. The "rt/" prefix is ROS 2's: a ROS 2 node sees /gazecast/<name>.
#pragma once

namespace gazecast::topic {

constexpr const char* kGaze = "rt/gazecast/gaze";
constexpr const char* kHands = "rt/gazecast/hands";
constexpr const char* kObjects = "rt/gazecast/objects";
constexpr const char* kForecast = "rt/gazecast/forecast";
constexpr const char* kStatus = "rt/gazecast/status";
constexpr const char* kAssist = "rt/gazecast/assist";

constexpr const char* kWorldFrame = "world";

}  // namespace gazecast::topic
