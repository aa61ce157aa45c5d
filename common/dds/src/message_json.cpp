#include "gazecast/dds/message_json.hpp"

namespace gazecast::dds {
namespace {

using nlohmann::json;

json HeaderJson(const std_msgs::msg::Header& h) {
  return {{"stamp", {{"sec", h.stamp().sec()}, {"nanosec", h.stamp().nanosec()}}},
          {"frame_id", h.frame_id()}};
}

std_msgs::msg::Header HeaderFromJson(const json& j) {
  std_msgs::msg::Header h;
  h.stamp().sec(j.at("stamp").at("sec").get<int32_t>());
  h.stamp().nanosec(j.at("stamp").at("nanosec").get<uint32_t>());
  h.frame_id(j.at("frame_id").get<std::string>());
  return h;
}

template <size_t N>
void ArrayFromJson(const json& j, std::array<double, N>* out) {
  if (!j.is_array() || j.size() != N)
    throw json::type_error::create(302, "expected an array of " + std::to_string(N) + " numbers", &j);
  for (size_t i = 0; i < N; ++i) (*out)[i] = j[i].is_null() ? NAN : j[i].get<double>();
}

json PoseJson(const gazecast_msgs::msg::HandPose& p) {
  return p.joints();
}

}  // namespace

json ToJson(const gazecast_msgs::msg::Hands& m) {
  return {{"header", HeaderJson(m.header())},
          {"device_id", m.device_id()},
          {"frame_index", m.frame_index()},
          {"left", m.left()},
          {"right", m.right()},
          {"left_tracked", m.left_tracked()},
          {"right_tracked", m.right_tracked()},
          {"left_confidence", m.left_confidence()},
          {"right_confidence", m.right_confidence()}};
}

json ToJson(const gazecast_msgs::msg::Gaze& m) {
  return {{"header", HeaderJson(m.header())},
          {"device_id", m.device_id()},
          {"fixation", m.fixation()},
          {"valid", m.valid()},
          {"confidence", m.confidence()}};
}

json ToJson(const gazecast_msgs::msg::Objects& m) {
  json objects = json::array();
  for (const auto& o : m.objects())
    objects.push_back({{"id", o.id()},
                       {"label", o.label()},
                       {"keypoint_count", o.keypoint_count()},
                       {"keypoints", o.keypoints()}});
  return {{"header", HeaderJson(m.header())}, {"device_id", m.device_id()}, {"objects", objects}};
}

json ToJson(const gazecast_msgs::msg::Forecast& m) {
  json frames = json::array();
  for (const auto& p : m.frames()) frames.push_back(PoseJson(p));
  return {{"header", HeaderJson(m.header())},
          {"device_id", m.device_id()},
          {"frame_period", m.frame_period()},
          {"input_frames", m.input_frames()},
          {"frames", frames},
          {"end_pose", PoseJson(m.end_pose())},
          {"moving_hand", m.moving_hand()},
          {"target_object_id", m.target_object_id()},
          {"target_probability", m.target_probability()},
          {"time_to_contact", m.time_to_contact()},
          {"model_id", m.model_id()},
          {"variant", m.variant()},
          {"server_id", m.server_id()},
          {"server_latency", m.server_latency()},
          {"out_of_distribution", m.out_of_distribution()}};
}

json ToJson(const gazecast_msgs::msg::Status& m) {
  json devices = json::array();
  for (const auto& d : m.devices())
    devices.push_back({{"device_id", d.device_id()},
                       {"state", d.state()},
                       {"hands_accepted", d.hands_accepted()},
                       {"hands_rejected", d.hands_rejected()},
                       {"gaze_accepted", d.gaze_accepted()},
                       {"gaze_rejected", d.gaze_rejected()},
                       {"objects_accepted", d.objects_accepted()},
                       {"objects_rejected", d.objects_rejected()},
                       {"forecasts", d.forecasts()},
                       {"forecasts_out_of_distribution", d.forecasts_out_of_distribution()},
                       {"forecasts_superseded", d.forecasts_superseded()},
                       {"forecast_lag", d.forecast_lag()}});
  json rejections = json::object();
  for (const auto& r : m.rejections()) rejections[r.reason()] = r.count();
  return {{"header", HeaderJson(m.header())},
          {"server_id", m.server_id()},
          {"model_id", m.model_id()},
          {"variant", m.variant()},
          {"devices", devices},
          {"forecasts_published", m.forecasts_published()},
          {"forecasts_due", m.forecasts_due()},
          {"forecasts_superseded", m.forecasts_superseded()},
          {"forecasts_dropped", m.forecasts_dropped()},
          {"samples_dropped", m.samples_dropped()},
          {"live_servers", m.live_servers()},
          {"samples_rejected", m.samples_rejected()},
          {"rejections", rejections},
          {"latency_p50", m.latency_p50()},
          {"latency_p90", m.latency_p90()},
          {"latency_p99", m.latency_p99()}};
}

json ToJson(const gazecast_msgs::msg::Assist& m) {
  return {{"header", HeaderJson(m.header())},
          {"device_id", m.device_id()},
          {"target_object_id", m.target_object_id()},
          {"target_label", m.target_label()},
          {"will_enter_zone", m.will_enter_zone()},
          {"time_to_contact", m.time_to_contact()},
          {"confidence", m.confidence()}};
}

gazecast_msgs::msg::Hands HandsFromJson(const json& j) {
  gazecast_msgs::msg::Hands m;
  m.header(HeaderFromJson(j.at("header")));
  m.device_id(j.at("device_id").get<std::string>());
  m.frame_index(j.at("frame_index").get<uint32_t>());
  ArrayFromJson(j.at("left"), &m.left());
  ArrayFromJson(j.at("right"), &m.right());
  m.left_tracked(j.at("left_tracked").get<bool>());
  m.right_tracked(j.at("right_tracked").get<bool>());
  m.left_confidence(j.at("left_confidence").get<float>());
  m.right_confidence(j.at("right_confidence").get<float>());
  return m;
}

gazecast_msgs::msg::Gaze GazeFromJson(const json& j) {
  gazecast_msgs::msg::Gaze m;
  m.header(HeaderFromJson(j.at("header")));
  m.device_id(j.at("device_id").get<std::string>());
  ArrayFromJson(j.at("fixation"), &m.fixation());
  m.valid(j.at("valid").get<bool>());
  m.confidence(j.at("confidence").get<float>());
  return m;
}

gazecast_msgs::msg::Objects ObjectsFromJson(const json& j) {
  gazecast_msgs::msg::Objects m;
  m.header(HeaderFromJson(j.at("header")));
  m.device_id(j.at("device_id").get<std::string>());
  for (const auto& o : j.at("objects")) {
    gazecast_msgs::msg::SceneObject w;
    w.id(o.at("id").get<int32_t>());
    w.label(o.at("label").get<std::string>());
    w.keypoint_count(o.at("keypoint_count").get<uint8_t>());
    ArrayFromJson(o.at("keypoints"), &w.keypoints());
    m.objects().push_back(w);
  }
  return m;
}

}  // namespace gazecast::dds
