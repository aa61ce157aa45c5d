// The shipped QoS profiles as Fast DDS reads them (config/gazecast_qos.xml; the network variants copy its
// endpoint profiles, cmake/GazecastQosVariant.cmake).
#include <gtest/gtest.h>

#include <fastrtps/attributes/PublisherAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

using eprosima::fastrtps::xmlparser::XMLP_ret;
using eprosima::fastrtps::xmlparser::XMLProfileManager;

const std::string kQosFile = std::string(GAZECAST_CONFIG_DIR) + "/gazecast_qos.xml";

std::vector<std::string> WriterProfiles(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  std::vector<std::string> names;
  const std::regex profile("<data_writer profile_name=\"([A-Za-z0-9_]+)\"");
  for (auto it = std::sregex_iterator(s.begin(), s.end(), profile); it != std::sregex_iterator(); ++it)
    names.push_back((*it)[1]);
  return names;
}

// A reader asks for a lost sample, and acknowledges, only when a heartbeat comes; Fast DDS adds one to the
// data once per send buffer (4 MiB here), so the period bounds how long a loss holds a stream.
TEST(QosProfiles, EveryReliableWriterHeartbeatsAtLeastEvery100Ms) {
  ASSERT_EQ(XMLProfileManager::loadXMLFile(kQosFile), XMLP_ret::XML_OK) << kQosFile;
  const std::vector<std::string> writers = WriterProfiles(kQosFile);
  ASSERT_GE(writers.size(), 6u);
  int reliable = 0;
  for (const std::string& name : writers) {
    eprosima::fastrtps::PublisherAttributes attributes;
    ASSERT_EQ(XMLProfileManager::fillPublisherAttributes(name, attributes), XMLP_ret::XML_OK) << name;
    if (attributes.qos.m_reliability.kind != eprosima::fastrtps::RELIABLE_RELIABILITY_QOS) continue;
    ++reliable;
    EXPECT_LE(attributes.times.heartbeatPeriod.to_ns(), 100'000'000) << name;
  }
  EXPECT_EQ(reliable, static_cast<int>(writers.size()));
}

}  // namespace
