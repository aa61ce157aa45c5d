// Checks on samples as they arrive on the wire; each returns why a sample is rejected, or nothing.
#pragma once

#include "gazecast_msgs/msg/Gaze.h"
#include "gazecast_msgs/msg/Hands.h"
#include "gazecast_msgs/msg/Objects.h"
#include "rejection.hpp"
#include "server_config.hpp"

namespace gazecast::server {

CheckResult CheckHands(const gazecast_msgs::msg::Hands& m, const ServerConfig& config);
CheckResult CheckGaze(const gazecast_msgs::msg::Gaze& m, const ServerConfig& config);
CheckResult CheckObjects(const gazecast_msgs::msg::Objects& m, const ServerConfig& config);

}  // namespace gazecast::server
