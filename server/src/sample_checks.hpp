// Checks on samples as they arrive on the wire; each returns the reason a sample is rejected, or nothing.
#pragma once

#include <optional>
#include <string>

#include "gazecast_msgs/msg/Gaze.h"
#include "gazecast_msgs/msg/Hands.h"
#include "gazecast_msgs/msg/Objects.h"
#include "server_config.hpp"

namespace gazecast::server {

using Rejection = std::optional<std::string>;

Rejection CheckHands(const gazecast_msgs::msg::Hands& m, const ServerConfig& config);
Rejection CheckGaze(const gazecast_msgs::msg::Gaze& m, const ServerConfig& config);
Rejection CheckObjects(const gazecast_msgs::msg::Objects& m, const ServerConfig& config);

}  // namespace gazecast::server
