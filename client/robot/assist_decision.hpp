// The robot's reading of a forecast: which object the hand is going for, whether it will enter that
// object's zone, and when.
#pragma once

#include <string>
#include <vector>

#include "gazecast/core/trial.hpp"
#include "gazecast_msgs/msg/Forecast.h"

namespace gazecast::robot {

struct AssistDecision {
  int target_object_id = -1;
  std::string target_label;
  bool will_enter_zone = false;
  double time_to_contact = 0.0;  // s
  double confidence = 0.0;

  // Decisions differ when the target or the zone verdict changes; time to contact alone does not count.
  bool SameAs(const AssistDecision& other) const {
    return target_object_id == other.target_object_id && will_enter_zone == other.will_enter_zone;
  }
};

struct DecisionOptions {
  double zone_radius = 0.08;     // m around the target's shape
  double min_probability = 0.3;  // below this the forecast names no target
};

AssistDecision Decide(const gazecast_msgs::msg::Forecast& forecast, const std::vector<SceneObject>& objects,
                      const DecisionOptions& options);

}  // namespace gazecast::robot
