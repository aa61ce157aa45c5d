// Wire messages as JSON, field for field: the logger's line format, which the player replays.
#pragma once

#include <nlohmann/json.hpp>

#include "gazecast/dds/convert.hpp"

namespace gazecast::dds {

nlohmann::json ToJson(const gazecast_msgs::msg::Hands& m);
nlohmann::json ToJson(const gazecast_msgs::msg::Gaze& m);
nlohmann::json ToJson(const gazecast_msgs::msg::Objects& m);
nlohmann::json ToJson(const gazecast_msgs::msg::Forecast& m);
nlohmann::json ToJson(const gazecast_msgs::msg::Status& m);
nlohmann::json ToJson(const gazecast_msgs::msg::Assist& m);

// Throw nlohmann::json::exception (type or missing field) on a malformed line.
gazecast_msgs::msg::Hands HandsFromJson(const nlohmann::json& j);
gazecast_msgs::msg::Gaze GazeFromJson(const nlohmann::json& j);
gazecast_msgs::msg::Objects ObjectsFromJson(const nlohmann::json& j);

}  // namespace gazecast::dds
