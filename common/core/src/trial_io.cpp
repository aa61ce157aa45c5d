#include "gazecast/core/trial_io.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace gazecast {
namespace {

using nlohmann::json;

[[noreturn]] void Fail(const std::string& origin, const std::string& field, const std::string& what) {
  throw TrialFormatError(origin + ": " + field + ": " + what);
}

json Vec3ToJson(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}

// Reads JSON objects field by field, naming the full path of any field that is missing or malformed.
class FieldReader {
 public:
  FieldReader(const json& node, std::string origin, std::string path)
      : node_(node), origin_(std::move(origin)), path_(std::move(path)) {}

  const json& Child(const std::string& key) const {
    if (!node_.is_object()) Fail(origin_, Path(), "expected an object");
    auto it = node_.find(key);
    if (it == node_.end()) Fail(origin_, Join(key), "missing field");
    return *it;
  }
  FieldReader Object(const std::string& key) const { return FieldReader(Child(key), origin_, Join(key)); }

  double Number(const std::string& key) const { return AsNumber(Child(key), Join(key)); }
  int Integer(const std::string& key) const {
    const json& v = Child(key);
    if (!v.is_number_integer()) Fail(origin_, Join(key), "expected an integer");
    return v.get<int>();
  }
  bool Boolean(const std::string& key) const {
    const json& v = Child(key);
    if (!v.is_boolean()) Fail(origin_, Join(key), "expected true or false");
    return v.get<bool>();
  }
  std::string String(const std::string& key) const {
    const json& v = Child(key);
    if (!v.is_string()) Fail(origin_, Join(key), "expected a string");
    return v.get<std::string>();
  }
  const json& Array(const std::string& key) const {
    const json& v = Child(key);
    if (!v.is_array()) Fail(origin_, Join(key), "expected an array");
    return v;
  }
  // A fixed-length array of finite numbers.
  std::vector<double> Numbers(const std::string& key, size_t expected) const {
    const json& v = Array(key);
    if (v.size() != expected)
      Fail(origin_, Join(key),
           "expected " + std::to_string(expected) + " numbers, got " + std::to_string(v.size()));
    std::vector<double> out(expected);
    for (size_t i = 0; i < expected; ++i) out[i] = AsNumber(v[i], Join(key) + "[" + std::to_string(i) + "]");
    return out;
  }
  Eigen::Vector3d Vec3(const std::string& key) const {
    auto n = Numbers(key, 3);
    return {n[0], n[1], n[2]};
  }
  FieldReader Element(const std::string& key, size_t i) const {
    return FieldReader(Array(key)[i], origin_, Join(key) + "[" + std::to_string(i) + "]");
  }
  const std::string& Origin() const { return origin_; }
  std::string Join(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

 private:
  std::string Path() const { return path_.empty() ? "(top level)" : path_; }
  double AsNumber(const json& v, const std::string& field) const {
    // nlohmann writes NaN and infinity as null, so null is how a non-finite value arrives.
    if (!v.is_number()) Fail(origin_, field, v.is_null() ? "not a finite number" : "expected a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) Fail(origin_, field, "not a finite number");
    return d;
  }

  const json& node_;
  std::string origin_;
  std::string path_;
};

json FrameToJson(const Frame& f) {
  return json{{"t", f.t},
              {"joints", std::vector<double>(f.joints.data(), f.joints.data() + kPoseDims)},
              {"tracked", json::array({f.tracked[0], f.tracked[1]})},
              {"gaze", Vec3ToJson(f.gaze)},
              {"gaze_valid", f.gaze_valid}};
}

Frame FrameFromJson(const FieldReader& r) {
  Frame f;
  f.t = r.Number("t");
  const auto joints = r.Numbers("joints", kPoseDims);
  f.joints = Eigen::Map<const Pose>(joints.data());
  const json& tracked = r.Array("tracked");
  if (tracked.size() != 2 || !tracked[0].is_boolean() || !tracked[1].is_boolean())
    Fail(r.Origin(), r.Join("tracked"), "expected [left, right] booleans");
  f.tracked[0] = tracked[0].get<bool>();
  f.tracked[1] = tracked[1].get<bool>();
  f.gaze = r.Vec3("gaze");
  f.gaze_valid = r.Boolean("gaze_valid");
  return f;
}

json ObjectToJson(const SceneObject& o) {
  json points = json::array();
  for (const auto& p : o.keypoints) points.push_back(Vec3ToJson(p));
  return json{{"id", o.id}, {"label", o.label}, {"keypoints", points}};
}

SceneObject ObjectFromJson(const FieldReader& r) {
  SceneObject o;
  o.id = r.Integer("id");
  o.label = r.String("label");
  const json& points = r.Array("keypoints");
  for (size_t i = 0; i < points.size(); ++i) {
    const std::string field = r.Join("keypoints") + "[" + std::to_string(i) + "]";
    if (!points[i].is_array() || points[i].size() != 3) Fail(r.Origin(), field, "expected [x, y, z]");
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) {
      if (!points[i][k].is_number()) Fail(r.Origin(), field, "not a finite number");
      p[k] = points[i][k].get<double>();
    }
    o.keypoints.push_back(p);
  }
  return o;
}

}  // namespace

void ValidateTrial(const Trial& trial, const std::string& origin) {
  if (trial.subject.empty()) Fail(origin, "subject", "must not be empty");
  if (trial.motion.empty()) Fail(origin, "motion", "must not be empty");
  if (!(trial.frame_rate > 0.0 && trial.frame_rate <= 1000.0))
    Fail(origin, "frame_rate", "must be in (0, 1000] Hz");
  if (trial.objects.size() > static_cast<size_t>(kMaxObjects))
    Fail(origin, "objects", "at most " + std::to_string(kMaxObjects) + " objects");
  std::set<int> ids;
  for (size_t i = 0; i < trial.objects.size(); ++i) {
    const auto& o = trial.objects[i];
    const std::string field = "objects[" + std::to_string(i) + "]";
    if (!ids.insert(o.id).second) Fail(origin, field + ".id", "duplicate id " + std::to_string(o.id));
    if (o.keypoints.empty() || o.keypoints.size() > static_cast<size_t>(kMaxKeypoints))
      Fail(origin, field + ".keypoints", "expected 1 to " + std::to_string(kMaxKeypoints) + " points");
    for (size_t k = 0; k < o.keypoints.size(); ++k)
      if (!o.keypoints[k].allFinite())
        Fail(origin, field + ".keypoints[" + std::to_string(k) + "]", "not a finite number");
  }
  if (trial.target_ids.empty()) Fail(origin, "targets", "at least one target object");
  for (int id : trial.target_ids)
    if (!ids.count(id)) Fail(origin, "targets", "no object with id " + std::to_string(id));
  if (trial.frames.empty()) Fail(origin, "frames", "no frames");
  if (trial.contact_frame < 0 || trial.contact_frame >= static_cast<int>(trial.frames.size()))
    Fail(
        origin, "contact_frame",
        std::to_string(trial.contact_frame) + " is outside [0, " + std::to_string(trial.frames.size()) + ")");
  for (size_t i = 0; i < trial.frames.size(); ++i) {
    const Frame& f = trial.frames[i];
    const std::string field = "frames[" + std::to_string(i) + "]";
    if (!std::isfinite(f.t)) Fail(origin, field + ".t", "not a finite number");
    if (i > 0 && !(f.t > trial.frames[i - 1].t))
      Fail(origin, field + ".t",
           "time does not increase (" + std::to_string(f.t) + " after " +
               std::to_string(trial.frames[i - 1].t) + ")");
    if (!f.joints.allFinite()) Fail(origin, field + ".joints", "not a finite number");
    if (!f.gaze.allFinite()) Fail(origin, field + ".gaze", "not a finite number");
  }
}

std::string TrialToJsonText(const Trial& trial) {
  json objects = json::array();
  for (const auto& o : trial.objects) objects.push_back(ObjectToJson(o));
  json frames = json::array();
  for (const auto& f : trial.frames) frames.push_back(FrameToJson(f));
  json doc = {{"format", kTrialFormatName},
              {"version", kTrialFormatVersion},
              {"subject", trial.subject},
              {"motion", trial.motion},
              {"hands", ToString(trial.hands)},
              {"frame_rate", trial.frame_rate},
              {"source", trial.source},
              {"objects", objects},
              {"targets", trial.target_ids},
              {"contact_frame", trial.contact_frame},
              {"frames", frames}};
  return doc.dump();
}

Trial TrialFromJsonText(const std::string& text, const std::string& origin) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number that overflows
    Fail(origin, "(file)", std::string("not valid JSON: ") + e.what());
  }
  FieldReader r(doc, origin, "");
  if (r.String("format") != kTrialFormatName)
    Fail(origin, "format", std::string("expected \"") + kTrialFormatName + "\"");
  const int version = r.Integer("version");
  if (version != kTrialFormatVersion)
    Fail(origin, "version",
         "unsupported version " + std::to_string(version) + " (this build reads " +
             std::to_string(kTrialFormatVersion) + ")");
  Trial t;
  t.subject = r.String("subject");
  t.motion = r.String("motion");
  if (!ParseHandsUsed(r.String("hands"), &t.hands)) Fail(origin, "hands", "expected left, right or both");
  t.frame_rate = r.Number("frame_rate");
  t.source = r.String("source");
  const json& objects = r.Array("objects");
  for (size_t i = 0; i < objects.size(); ++i) t.objects.push_back(ObjectFromJson(r.Element("objects", i)));
  const json& targets = r.Array("targets");
  for (size_t i = 0; i < targets.size(); ++i) {
    if (!targets[i].is_number_integer())
      Fail(origin, "targets[" + std::to_string(i) + "]", "expected an integer object id");
    t.target_ids.push_back(targets[i].get<int>());
  }
  t.contact_frame = r.Integer("contact_frame");
  const json& frames = r.Array("frames");
  t.frames.reserve(frames.size());
  for (size_t i = 0; i < frames.size(); ++i) t.frames.push_back(FrameFromJson(r.Element("frames", i)));
  ValidateTrial(t, origin);
  return t;
}

void WriteTrial(const Trial& trial, const std::string& path) {
  ValidateTrial(trial, path);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << TrialToJsonText(trial) << '\n';
  if (!out.flush()) throw std::runtime_error(path + ": write failed");
}

Trial ReadTrial(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TrialFormatError(path + ": cannot open");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return TrialFromJsonText(buffer.str(), path);
}

std::string TrialFileName(const Trial& trial, int index_within_motion) {
  char index[16];
  std::snprintf(index, sizeof(index), "%02d", index_within_motion);
  return trial.subject + "_" + trial.motion + "_" + index + kTrialFileSuffix;
}

std::vector<std::string> ListTrialFiles(const std::string& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw std::runtime_error(dir + ": not a folder");
  std::vector<std::string> files;
  const std::string suffix = kTrialFileSuffix;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<Trial> LoadDataset(const std::string& dir) {
  std::vector<Trial> trials;
  for (const auto& file : ListTrialFiles(dir)) trials.push_back(ReadTrial(file));
  if (trials.empty()) throw std::runtime_error(dir + ": no *" + std::string(kTrialFileSuffix) + " files");
  return trials;
}

}  // namespace gazecast
