#include "example_args.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <stdexcept>

namespace gazecast_example {
namespace {

// `parse` is std::stoi or std::stod; the whole value must be a number.
template <class Parse>
auto Number(const std::string& option, const std::string& value, Parse parse) {
  try {
    std::size_t used = 0;
    const auto number = parse(value, &used);
    if (used == value.size()) return number;
  } catch (const std::logic_error&) {
  }
  throw std::invalid_argument(option + ": expected a number, got '" + value + "'");
}

int Int(const std::string& s, std::size_t* used) {
  return std::stoi(s, used);
}
double Double(const std::string& s, std::size_t* used) {
  return std::stod(s, used);
}

}  // namespace

Args ParseArgs(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; i += 2) {
    const std::string option = argv[i];
    if (i + 1 >= argc) throw std::invalid_argument(option + ": needs a value");
    const std::string value = argv[i + 1];
    if (option == "--domain")
      a.domain = Number(option, value, Int);
    else if (option == "--qos")
      a.qos_file = value;
    else if (option == "--timeout")
      a.timeout = Number(option, value, Double);
    else if (option == "--count")
      a.count = Number(option, value, Int);
    else if (option == "--max-age")
      a.max_age = Number(option, value, Double);
    else if (option == "--device")
      a.devices.push_back(value);
    else
      throw std::invalid_argument(option + ": unknown option");
  }
  return a;
}

void LoadProfiles(const Args& args) {
  using eprosima::fastdds::dds::DomainParticipantFactory;
  if (args.qos_file.empty()) return;
  if (DomainParticipantFactory::get_instance()->load_XML_profiles_file(args.qos_file) !=
      eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("cannot load the QoS profiles " + args.qos_file);
}

}  // namespace gazecast_example
