#include "assist_decision.hpp"

#include "gazecast/dds/convert.hpp"

namespace gazecast::robot {

AssistDecision Decide(const gazecast_msgs::msg::Forecast& forecast, const std::vector<SceneObject>& objects,
                      const DecisionOptions& options) {
  AssistDecision d;
  d.time_to_contact = forecast.time_to_contact();
  d.confidence = forecast.target_probability();
  if (forecast.target_object_id() < 0 || forecast.target_probability() < options.min_probability) return d;
  const SceneObject* target = nullptr;
  for (const auto& o : objects)
    if (o.id == forecast.target_object_id()) target = &o;
  d.target_object_id = forecast.target_object_id();
  if (!target) return d;  // the scene has not arrived (yet): a target without a zone to test
  d.target_label = target->label;
  const Side hand = forecast.moving_hand() == 0 ? Side::kLeft : Side::kRight;
  for (const auto& pose : forecast.frames())
    if (target->DistanceTo(PalmPosition(dds::FromHandPose(pose), hand)) <= options.zone_radius)
      d.will_enter_zone = true;
  if (target->DistanceTo(PalmPosition(dds::FromHandPose(forecast.end_pose()), hand)) <= options.zone_radius)
    d.will_enter_zone = true;
  return d;
}

}  // namespace gazecast::robot
