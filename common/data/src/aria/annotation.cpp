#include "gazecast/data/aria/annotation.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace gazecast::aria {
namespace {

using nlohmann::json;

class Fields {
 public:
  Fields(const json& doc, const std::string& origin) : doc_(doc), origin_(origin) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& problem) const {
    throw AnnotationError(origin_ + ": " + field + ": " + problem);
  }
  bool Has(const std::string& key) const { return doc_.contains(key) && !doc_[key].is_null(); }
  const json& Get(const std::string& key) const {
    if (!Has(key)) Fail(key, "missing field");
    return doc_[key];
  }
  std::string String(const std::string& key) const {
    if (!Get(key).is_string() || Get(key).get<std::string>().empty())
      Fail(key, "expected a non-empty string");
    return Get(key).get<std::string>();
  }
  double Number(const json& v, const std::string& field) const {
    if (!v.is_number() || !std::isfinite(v.get<double>())) Fail(field, "expected a finite number");
    return v.get<double>();
  }
  std::int64_t Integer(const json& v, const std::string& field) const {
    if (!v.is_number_integer()) Fail(field, "expected an integer");
    return v.get<std::int64_t>();
  }
  std::vector<double> Numbers(const json& v, const std::string& field, size_t count) const {
    if (!v.is_array() || v.size() != count) Fail(field, "expected " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (size_t i = 0; i < count; ++i) out.push_back(Number(v[i], field + "[" + std::to_string(i) + "]"));
    return out;
  }

 private:
  const json& doc_;
  const std::string& origin_;
};

SceneObject ParseObject(const Fields& f, const json& node, const std::string& field) {
  if (!node.is_object()) f.Fail(field, "expected an object");
  SceneObject o;
  if (!node.contains("id")) f.Fail(field + ".id", "missing field");
  o.id = static_cast<int>(f.Integer(node["id"], field + ".id"));
  if (!node.contains("label") || !node["label"].is_string()) f.Fail(field + ".label", "expected a string");
  o.label = node["label"].get<std::string>();
  const std::string points_field = field + ".keypoints";
  if (!node.contains("keypoints") || !node["keypoints"].is_array()) f.Fail(points_field, "expected an array");
  const json& points = node["keypoints"];
  if (points.empty() || points.size() > static_cast<size_t>(kMaxKeypoints))
    f.Fail(points_field, "expected 1 to " + std::to_string(kMaxKeypoints) + " points");
  for (size_t i = 0; i < points.size(); ++i) {
    const auto p = f.Numbers(points[i], points_field + "[" + std::to_string(i) + "]", 3);
    o.keypoints.emplace_back(p[0], p[1], p[2]);
  }
  return o;
}

Eigen::Isometry3d ParseTransform(const Fields& f, const json& node, const std::string& field) {
  if (!node.is_object()) f.Fail(field, "expected {\"translation\": [x, y, z], \"quaternion_xyzw\": [...]}");
  if (!node.contains("translation")) f.Fail(field + ".translation", "missing field");
  if (!node.contains("quaternion_xyzw")) f.Fail(field + ".quaternion_xyzw", "missing field");
  const auto t = f.Numbers(node["translation"], field + ".translation", 3);
  const auto q = f.Numbers(node["quaternion_xyzw"], field + ".quaternion_xyzw", 4);
  const Eigen::Quaterniond rotation(q[3], q[0], q[1], q[2]);
  if (std::abs(rotation.norm() - 1.0) > 1e-3) f.Fail(field + ".quaternion_xyzw", "not a unit quaternion");
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = rotation.normalized().toRotationMatrix();
  transform.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return transform;
}

}  // namespace

Annotation ParseAnnotation(const std::string& json_text, const std::string& origin) {
  json doc;
  try {
    doc = json::parse(json_text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number that overflows
    throw AnnotationError(origin + ": not valid JSON: " + e.what());
  }
  if (!doc.is_object()) throw AnnotationError(origin + ": expected a JSON object");
  const Fields f(doc, origin);
  Annotation a;
  a.subject = f.String("subject");
  a.motion = f.String("motion");
  if (std::find(kMotions.begin(), kMotions.end(), a.motion) == kMotions.end()) {
    std::string names;
    for (const auto& m : kMotions) names += (names.empty() ? "" : ", ") + m;
    f.Fail("motion", "'" + a.motion + "' is not one of " + names);
  }
  if (!ParseHandsUsed(f.String("hands"), &a.hands)) f.Fail("hands", "expected left, right or both");
  if (f.Has("frame_rate")) {
    a.frame_rate = f.Number(doc["frame_rate"], "frame_rate");
    if (!(*a.frame_rate > 0.0 && *a.frame_rate <= 1000.0)) f.Fail("frame_rate", "must be in (0, 1000] Hz");
  }
  if (f.Has("window_us")) {
    const json& window = doc["window_us"];
    if (!window.is_array() || window.size() != 2) f.Fail("window_us", "expected [start_us, end_us]");
    a.window_start_us = f.Integer(window[0], "window_us[0]");
    a.window_end_us = f.Integer(window[1], "window_us[1]");
    if (*a.window_end_us <= *a.window_start_us) f.Fail("window_us", "end must be after start");
  }
  const json& objects = f.Get("objects");
  if (!objects.is_array() || objects.empty() || objects.size() > static_cast<size_t>(kMaxObjects))
    f.Fail("objects", "expected 1 to " + std::to_string(kMaxObjects) + " objects");
  for (size_t i = 0; i < objects.size(); ++i)
    a.objects.push_back(ParseObject(f, objects[i], "objects[" + std::to_string(i) + "]"));
  const json& targets = f.Get("targets");
  if (!targets.is_array() || targets.empty()) f.Fail("targets", "expected a non-empty array of object ids");
  for (size_t i = 0; i < targets.size(); ++i) {
    const int id = static_cast<int>(f.Integer(targets[i], "targets[" + std::to_string(i) + "]"));
    const bool known =
        std::any_of(a.objects.begin(), a.objects.end(), [id](const SceneObject& o) { return o.id == id; });
    if (!known) f.Fail("targets[" + std::to_string(i) + "]", "no object with id " + std::to_string(id));
    a.target_ids.push_back(id);
  }
  if (f.Has("contact_time_us") == f.Has("contact_frame"))
    f.Fail("contact_time_us", "give exactly one of contact_time_us and contact_frame");
  if (f.Has("contact_time_us")) a.contact_time_us = f.Integer(doc["contact_time_us"], "contact_time_us");
  if (f.Has("contact_frame")) {
    a.contact_frame = static_cast<int>(f.Integer(doc["contact_frame"], "contact_frame"));
    if (*a.contact_frame < 0) f.Fail("contact_frame", "must not be negative");
  }
  if (f.Has("T_device_cpf")) a.device_from_cpf = ParseTransform(f, doc["T_device_cpf"], "T_device_cpf");
  return a;
}

Annotation ReadAnnotation(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw AnnotationError(path + ": cannot open");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return ParseAnnotation(buffer.str(), path);
}

}  // namespace gazecast::aria
