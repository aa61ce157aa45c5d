// The ROS 2 message package (ros2/gazecast_msgs/msg) and the IDL (idl/gazecast_msgs/msg) must describe
// the same wire types, field by field, in the same order. The .msg files are read by ROS 2's own translator
// (`rosidl translate --to idl`, Debian's rosidl-tools), and its IDL is compared with ours.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "child_process.hpp"

namespace {

namespace fs = std::filesystem;

struct Field {
  std::string type;  // ROS 2 .msg spelling, e.g. "float64[63]", "SceneObject[<=8]", "std_msgs/Header"
  std::string name;
  bool operator==(const Field& o) const { return type == o.type && name == o.name; }
};

std::ostream& operator<<(std::ostream& os, const Field& f) {
  return os << f.type << " " << f.name;
}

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

// Our IDL's spelling (OMG: "unsigned long") and ROS 2's ("uint32") of one type; octet and uint8 are the same
// byte on the wire.
std::string RosType(std::string idl) {
  static const std::map<std::string, std::string> kPrimitives = {{"double", "float64"},
                                                                 {"float", "float32"},
                                                                 {"long", "int32"},
                                                                 {"int32", "int32"},
                                                                 {"unsigned long", "uint32"},
                                                                 {"uint32", "uint32"},
                                                                 {"octet", "uint8"},
                                                                 {"uint8", "uint8"},
                                                                 {"boolean", "bool"},
                                                                 {"string", "string"},
                                                                 {"int8", "int8"},
                                                                 {"long long", "int64"},
                                                                 {"int64", "int64"},
                                                                 {"unsigned long long", "uint64"},
                                                                 {"uint64", "uint64"},
                                                                 {"short", "int16"},
                                                                 {"int16", "int16"},
                                                                 {"unsigned short", "uint16"},
                                                                 {"uint16", "uint16"}};
  idl = std::regex_replace(idl, std::regex("\\s+"), " ");
  if (auto it = kPrimitives.find(idl); it != kPrimitives.end()) return it->second;
  std::smatch m;
  if (std::regex_match(idl, m, std::regex("(\\w+)::msg::(\\w+)")))
    return m[1] == "gazecast_msgs" ? std::string(m[2]) : std::string(m[1]) + "/" + std::string(m[2]);
  return "?" + idl;
}

// Annotations such as ROS 2's @verbatim (language="comment", text="...") carry no field.
std::string StripAnnotations(const std::string& text) {
  return std::regex_replace(text, std::regex(R"re(@\w+\s*\((?:[^()"]|"(?:[^"\\]|\\.)*")*\))re"), " ");
}

std::vector<Field> ParseIdlStruct(const fs::path& p) {
  const std::string text = StripAnnotations(StripComments(Read(p), "//"));
  std::smatch body;
  if (!std::regex_search(text, body, std::regex("struct\\s+\\w+\\s*\\{([^}]*)\\}"))) return {};
  // ROS 2 names its arrays: "typedef double double__3[3];" then "double__3 fixation;".
  std::map<std::string, std::string> typedefs;
  const std::regex typedef_line("typedef\\s+([\\w:]+(?:\\s+[\\w:]+)*?)\\s+(\\w+)\\s*\\[(\\d+)\\]\\s*;");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), typedef_line); it != std::sregex_iterator();
       ++it)
    typedefs[(*it)[2]] = RosType((*it)[1]) + "[" + std::string((*it)[3]) + "]";
  std::vector<Field> fields;
  const std::string members = body[1];
  const std::regex member(
      "\\s*(sequence\\s*<\\s*([\\w:]+)\\s*(?:,\\s*(\\d+))?\\s*>|[\\w:]+(?:\\s+[\\w:]+)*?)\\s+(\\w+)\\s*(?:\\["
      "(\\d+)\\])?\\s*;");
  for (auto it = std::sregex_iterator(members.begin(), members.end(), member); it != std::sregex_iterator();
       ++it) {
    const auto& m = *it;
    std::string type;
    if (m[2].matched)
      type = RosType(m[2]) + (m[3].matched ? "[<=" + std::string(m[3]) + "]" : "[]");
    else if (auto t = typedefs.find(m[1]); t != typedefs.end() && !m[5].matched)
      type = t->second;
    else
      type = RosType(m[1]) + (m[5].matched ? "[" + std::string(m[5]) + "]" : "");
    fields.push_back({type, m[4]});
  }
  return fields;
}

const fs::path kRepo = fs::path(GAZECAST_TEST_DATA).parent_path().parent_path();

// ROS 2's IDL of every .msg, in `out`.
void Translate(const fs::path& out) {
  ASSERT_TRUE(fs::exists("/usr/bin/rosidl"))
      << "needs ROS 2's translator: scripts/install-deps.sh (rosidl-tools)";
  std::vector<std::string> command = {"/usr/bin/rosidl", "translate",    "--to", "idl", "-o",
                                      out.string(),      "gazecast_msgs"};
  for (const auto& entry : fs::directory_iterator(kRepo / "ros2/gazecast_msgs/msg"))
    command.push_back((kRepo / "ros2/gazecast_msgs").string() + ":msg/" + entry.path().filename().string());
  gazecast::testing::ChildProcess rosidl(command, (out / "rosidl.txt").string());
  ASSERT_EQ(rosidl.Wait(60), 0) << rosidl.Output();
}

TEST(MsgIdlAgreement, EveryMessageMatchesItsIdlFieldByField) {
  const fs::path translated = fs::temp_directory_path() / ("gazecast_rosidl_" + std::to_string(::getpid()));
  fs::create_directories(translated);
  ASSERT_NO_FATAL_FAILURE(Translate(translated));
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(kRepo / "ros2/gazecast_msgs/msg")) {
    const std::string name = entry.path().stem().string();
    const fs::path idl = kRepo / "idl/gazecast_msgs/msg" / (name + ".idl");
    ASSERT_TRUE(fs::exists(idl)) << name << ".msg has no IDL";
    const auto ros_fields = ParseIdlStruct(translated / "msg" / (name + ".idl"));
    ASSERT_FALSE(ros_fields.empty()) << name << ": rosidl wrote no struct";
    EXPECT_EQ(ros_fields, ParseIdlStruct(idl)) << name;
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
  fs::remove_all(translated);
}

TEST(MsgIdlAgreement, TheComparisonSeesAMismatch) {
  const fs::path dir = fs::temp_directory_path() / ("gazecast_msg_check_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "Ros.idl") << "module gazecast_msgs { module msg { typedef double double__3[3];\n"
                                    "struct A {\n"
                                    "@verbatim (language=\"comment\", text=\"m; {it} (here)\")\n"
                                    "double__3 fixation; uint32 count; uint8 kind; }; }; };";
  std::ofstream(dir / "Ours.idl") << "module gazecast_msgs { module msg { struct A { double fixation[4]; "
                                     "unsigned long count; octet kind; }; }; };";
  EXPECT_FALSE(ParseIdlStruct(dir / "Ros.idl") == ParseIdlStruct(dir / "Ours.idl"));
  std::ofstream(dir / "Ours.idl") << "module gazecast_msgs { module msg { struct A { double fixation[3]; "
                                     "unsigned long count; octet kind; }; }; };";
  EXPECT_EQ(ParseIdlStruct(dir / "Ros.idl"), ParseIdlStruct(dir / "Ours.idl"));
  EXPECT_EQ(ParseIdlStruct(dir / "Ours.idl").size(), 3u);
  fs::remove_all(dir);
}

}  // namespace
