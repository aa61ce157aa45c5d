#include "gazecast/dds/convert.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "gazecast/dds/topics.hpp"

namespace gazecast::dds {

builtin_interfaces::msg::Time ToStamp(double seconds) {
  builtin_interfaces::msg::Time stamp;
  const double whole = std::floor(seconds);
  stamp.sec(static_cast<int32_t>(whole));
  stamp.nanosec(static_cast<uint32_t>(std::min(999999999.0, std::round((seconds - whole) * 1e9))));
  return stamp;
}

double FromStamp(const builtin_interfaces::msg::Time& stamp) {
  return stamp.sec() + stamp.nanosec() * 1e-9;
}

double WallClockSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std_msgs::msg::Header MakeHeader(double stamp_seconds) {
  std_msgs::msg::Header header;
  header.stamp(ToStamp(stamp_seconds));
  header.frame_id(topic::kWorldFrame);
  return header;
}

gazecast_msgs::msg::Hands ToHandsMessage(const Frame& frame, const std::string& device, uint32_t frame_index,
                                         double stamp) {
  gazecast_msgs::msg::Hands m;
  m.header(MakeHeader(stamp));
  m.device_id(device);
  m.frame_index(frame_index);
  for (int i = 0; i < kHandDims; ++i) {
    m.left()[i] = frame.joints[i];
    m.right()[i] = frame.joints[kHandDims + i];
  }
  m.left_tracked(frame.tracked[0]);
  m.right_tracked(frame.tracked[1]);
  m.left_confidence(frame.tracked[0] ? 0.9f : 0.0f);
  m.right_confidence(frame.tracked[1] ? 0.9f : 0.0f);
  return m;
}

gazecast_msgs::msg::Gaze ToGazeMessage(const Frame& frame, const std::string& device, double stamp) {
  gazecast_msgs::msg::Gaze m;
  m.header(MakeHeader(stamp));
  m.device_id(device);
  m.fixation({frame.gaze.x(), frame.gaze.y(), frame.gaze.z()});
  m.valid(frame.gaze_valid);
  m.confidence(frame.gaze_valid ? 0.9f : 0.0f);
  return m;
}

gazecast_msgs::msg::Objects ToObjectsMessage(const std::vector<SceneObject>& objects,
                                             const std::string& device, double stamp) {
  gazecast_msgs::msg::Objects m;
  m.header(MakeHeader(stamp));
  m.device_id(device);
  for (const auto& o : objects) {
    gazecast_msgs::msg::SceneObject w;
    w.id(o.id);
    w.label(o.label);
    w.keypoint_count(static_cast<uint8_t>(o.keypoints.size()));
    for (size_t k = 0; k < o.keypoints.size() && k < static_cast<size_t>(kMaxKeypoints); ++k)
      for (int c = 0; c < 3; ++c) w.keypoints()[3 * k + c] = o.keypoints[k][c];
    m.objects().push_back(w);
  }
  return m;
}

gazecast_msgs::msg::HandPose ToHandPose(const Pose& pose) {
  gazecast_msgs::msg::HandPose p;
  ToHandPoseInto(pose, &p);
  return p;
}

void ToHandPoseInto(const Pose& pose, gazecast_msgs::msg::HandPose* p) {
  Eigen::Map<Pose>(p->joints().data()) = pose;
}

void ToForecastMessageInto(const Forecast& forecast, const ForecastLabels& labels,
                           gazecast_msgs::msg::Forecast* m) {
  m->header().stamp(ToStamp(labels.newest_stamp));
  m->header().frame_id().assign(topic::kWorldFrame);
  m->device_id().assign(labels.device_id);
  m->frame_period(labels.frame_period);
  m->input_frames(labels.input_frames);
  m->frames().resize(forecast.frames.size());
  for (size_t i = 0; i < forecast.frames.size(); ++i) ToHandPoseInto(forecast.frames[i], &m->frames()[i]);
  ToHandPoseInto(forecast.end_pose, &m->end_pose());
  m->moving_hand(static_cast<uint8_t>(forecast.moving_hand));
  m->target_object_id(forecast.target_object_id);
  m->target_probability(static_cast<float>(forecast.target_probability));
  m->time_to_contact(forecast.time_to_contact);
  m->model_id().assign(labels.model_id);
  m->variant().assign(labels.variant);
  m->server_id().assign(labels.server_id);
  m->out_of_distribution(forecast.out_of_distribution);
}

Pose FromHandPose(const gazecast_msgs::msg::HandPose& pose) {
  return Eigen::Map<const Pose>(pose.joints().data());
}

Frame FromHandsMessage(const gazecast_msgs::msg::Hands& message) {
  Frame f;
  f.t = FromStamp(message.header().stamp());
  for (int i = 0; i < kHandDims; ++i) {
    f.joints[i] = message.left()[i];
    f.joints[kHandDims + i] = message.right()[i];
  }
  f.tracked[0] = message.left_tracked();
  f.tracked[1] = message.right_tracked();
  return f;
}

std::vector<SceneObject> FromObjectsMessage(const gazecast_msgs::msg::Objects& message) {
  std::vector<SceneObject> objects;
  for (const auto& w : message.objects()) {
    const std::string name = "object " + std::to_string(w.id());
    if (w.keypoint_count() < 1 || w.keypoint_count() > kMaxKeypoints)
      throw std::invalid_argument(name + ": keypoint_count " + std::to_string(w.keypoint_count()) +
                                  " outside 1..4");
    SceneObject o;
    o.id = w.id();
    o.label = w.label();
    for (int k = 0; k < w.keypoint_count(); ++k) {
      const Eigen::Vector3d p(w.keypoints()[3 * k], w.keypoints()[3 * k + 1], w.keypoints()[3 * k + 2]);
      if (!p.allFinite())
        throw std::invalid_argument(name + ": key point " + std::to_string(k) + " is not finite");
      o.keypoints.push_back(p);
    }
    objects.push_back(o);
  }
  return objects;
}

}  // namespace gazecast::dds
