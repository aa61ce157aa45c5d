// The ROS 2 message package (ros2/gazecast_msgs/msg) and the IDL (idl/gazecast_msgs/msg) must describe
// the same wire types, field by field, in the same order.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

namespace {

namespace fs = std::filesystem;

struct Field {
  std::string type;  // ROS 2 spelling, e.g. "float64[63]", "SceneObject[<=8]", "std_msgs/Header"
  std::string name;
  bool operator==(const Field& o) const { return type == o.type && name == o.name; }
};

std::ostream& operator<<(std::ostream& os, const Field& f) { return os << f.type << " " << f.name; }

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string StripComments(std::string text, const std::string& marker) {
  std::stringstream in(text), out;
  std::string line;
  while (std::getline(in, line)) out << line.substr(0, line.find(marker)) << "\n";
  return out.str();
}

std::vector<Field> ParseMsg(const fs::path& p) {
  std::vector<Field> fields;
  std::stringstream in(StripComments(Read(p), "#"));
  std::string type, name;
  while (in >> type >> name) fields.push_back({type, name});
  return fields;
}

std::string RosType(std::string idl) {
  static const std::map<std::string, std::string> kPrimitives = {
      {"double", "float64"}, {"float", "float32"},          {"long", "int32"},
      {"unsigned long", "uint32"}, {"octet", "uint8"},      {"boolean", "bool"},
      {"string", "string"},  {"unsigned long long", "uint64"}};
  idl = std::regex_replace(idl, std::regex("\\s+"), " ");
  if (auto it = kPrimitives.find(idl); it != kPrimitives.end()) return it->second;
  std::smatch m;
  if (std::regex_match(idl, m, std::regex("(\\w+)::msg::(\\w+)")))
    return m[1] == "gazecast_msgs" ? std::string(m[2]) : std::string(m[1]) + "/" + std::string(m[2]);
  return "?" + idl;
}

std::vector<Field> ParseIdlStruct(const fs::path& p) {
  const std::string text = StripComments(Read(p), "//");
  std::smatch body;
  if (!std::regex_search(text, body, std::regex("struct\\s+\\w+\\s*\\{([^}]*)\\}"))) return {};
  std::vector<Field> fields;
  const std::string members = body[1];
  const std::regex member(
      "\\s*(sequence\\s*<\\s*([\\w:]+)\\s*(?:,\\s*(\\d+))?\\s*>|[\\w:]+(?:\\s+[\\w:]+)*?)\\s+(\\w+)\\s*(?:\\[(\\d+)\\])?\\s*;");
  for (auto it = std::sregex_iterator(members.begin(), members.end(), member); it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    std::string type;
    if (m[2].matched) type = RosType(m[2]) + (m[3].matched ? "[<=" + std::string(m[3]) + "]" : "[]");
    else type = RosType(m[1]) + (m[5].matched ? "[" + std::string(m[5]) + "]" : "");
    fields.push_back({type, m[4]});
  }
  return fields;
}

const fs::path kRepo = fs::path(GAZECAST_TEST_DATA).parent_path().parent_path();

TEST(MsgIdlAgreement, EveryMessageMatchesItsIdlFieldByField) {
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(kRepo / "ros2/gazecast_msgs/msg")) {
    const std::string name = entry.path().stem().string();
    const fs::path idl = kRepo / "idl/gazecast_msgs/msg" / (name + ".idl");
    ASSERT_TRUE(fs::exists(idl)) << name << ".msg has no IDL";
    const auto msg_fields = ParseMsg(entry.path()), idl_fields = ParseIdlStruct(idl);
    ASSERT_FALSE(msg_fields.empty()) << name;
    EXPECT_EQ(msg_fields, idl_fields) << name;
    ++compared;
  }
  int idl_count = 0;
  for (const auto& entry : fs::directory_iterator(kRepo / "idl/gazecast_msgs/msg")) {
    ++idl_count;
    EXPECT_TRUE(fs::exists(kRepo / "ros2/gazecast_msgs/msg" / (entry.path().stem().string() + ".msg")))
        << entry.path() << " has no .msg";
  }
  EXPECT_EQ(compared, idl_count);
  EXPECT_GE(compared, 9);
}

TEST(MsgIdlAgreement, TheParsersSeeAMismatch) {
  const fs::path dir = fs::temp_directory_path() / "gazecast_msg_check";
  fs::create_directories(dir);
  std::ofstream(dir / "A.msg") << "float64[3] fixation\nbool valid\n";
  std::ofstream(dir / "A.idl") << "module gazecast_msgs { module msg { struct A { double fixation[4]; boolean valid; }; }; };";
  EXPECT_FALSE(ParseMsg(dir / "A.msg") == ParseIdlStruct(dir / "A.idl"));
  std::ofstream(dir / "A.idl") << "module gazecast_msgs { module msg { struct A { double fixation[3]; boolean valid; }; }; };";
  EXPECT_TRUE(ParseMsg(dir / "A.msg") == ParseIdlStruct(dir / "A.idl"));
  fs::remove_all(dir);
}

}  // namespace
