// The player's time line: each device's trials in turn, every device's samples merged in time order.
#include <gtest/gtest.h>

#include <map>

#include "gazecast/data/synth/generator.hpp"
#include "schedule.hpp"

namespace gazecast::player {
namespace {

std::map<std::string, double> FirstEventOfEachDevice(const std::vector<Event>& events) {
  std::map<std::string, double> first;
  for (const Event& e : events) {
    const std::string device = std::visit([](const auto& m) { return m.device_id(); }, e.message);
    first.emplace(device, e.at);
  }
  return first;
}

TEST(PlayerSchedule, AStartSpreadDelaysDeviceIByIOverNOfItAndKeepsTheTimeLineInOrder) {
  const std::vector<Trial> trials = synth::GenerateSubject(0, synth::SynthOptions{});
  ScheduleOptions options;
  options.devices = 4;
  const auto aligned = FirstEventOfEachDevice(ScheduleTrials(trials, options));
  ASSERT_EQ(aligned.size(), 4u);
  for (const auto& [device, at] : aligned) EXPECT_EQ(at, 0.0) << device;

  options.start_spread_s = 1.0 / 30;
  const auto events = ScheduleTrials(trials, options);
  const auto spread = FirstEventOfEachDevice(events);
  for (int d = 0; d < 4; ++d) EXPECT_NEAR(spread.at(DeviceName(options, d)), d / 4.0 / 30, 1e-12);
  for (size_t i = 1; i < events.size(); ++i) ASSERT_LE(events[i - 1].at, events[i].at);
}

}  // namespace
}  // namespace gazecast::player
