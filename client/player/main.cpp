// gazecast-player: plays grasp trials as live sensor streams (hands, gaze, objects) for N devices.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

#include "fault_injector.hpp"
#include "gazecast/cli_args.hpp"
#include "gazecast/dds/endpoints.hpp"
#include "gazecast/dds/topics.hpp"
#include "gazecast/stop_signals.hpp"
#include "gazecast/synth/generator.hpp"
#include "gazecast/trial_io.hpp"
#include "gazecast_msgs/msg/GazePubSubTypes.h"
#include "gazecast_msgs/msg/HandsPubSubTypes.h"
#include "gazecast_msgs/msg/ObjectsPubSubTypes.h"
#include "schedule.hpp"

namespace gazecast::player {
namespace {

constexpr const char* kUsage =
    "usage: gazecast-player (--data DIR | --synth-subjects N | --recording FILE) [options]\n"
    "Plays trials as live streams on rt/gazecast/{hands,gaze,objects}.\n"
    "  --data DIR            a data set folder of *.trial.json\n"
    "  --synth-subjects N    synthetic subjects generated on the fly (--seed S, default 1)\n"
    "  --recording FILE      a gazecast-logger recording, replayed with its own timing and stamps\n"
    "  --devices N           play as N devices at once (glasses-01 ..), default 1\n"
    "  --trials K            at most K trials per device\n"
    "  --speed X             1 = real time (default), 4 = four times faster, 0 = as fast as possible\n"
    "  --wait-for-server S   wait up to S s (default 10) for the subscribers before playing\n"
    "  --readers N           subscribers to wait for on every sensor topic (default 1: the server)\n"
    "  --linger S            stay S s after playing, keeping the scenes for late joiners\n"
    "  --qos FILE, --domain N\n"
    "faults (for tests): --drop P --nan P --jitter S --clock-jump-every K --bad-frame-id P --fault-seed N\n";

std::vector<Trial> LoadTrials(const Args& args) {
  if (args.Has("data")) return LoadDataset(args.Require("data"));
  synth::SynthOptions options;
  options.seed = static_cast<uint64_t>(args.GetInt("seed", 1));
  std::vector<Trial> trials;
  const long subjects = args.GetInt("synth-subjects", 1);
  for (int s = 0; s < subjects; ++s)
    for (auto& t : synth::GenerateSubject(s, options)) trials.push_back(std::move(t));
  return trials;
}

}  // namespace

int RunPlayer(int argc, char** argv) {
  const Args args(argc, argv,
                  {"data", "synth-subjects", "seed", "recording", "devices", "trials", "speed", "qos",
                   "domain", "wait-for-server", "readers", "linger", "drop", "nan", "jitter",
                   "clock-jump-every", "bad-frame-id", "fault-seed"},
                  {"help"});
  if (args.Has("help") || !(args.Has("data") || args.Has("synth-subjects") || args.Has("recording"))) {
    std::fputs(kUsage, args.Has("help") ? stdout : stderr);
    return args.Has("help") ? 0 : 2;
  }
  const double speed = args.GetDouble("speed", 1.0);
  if (speed < 0) throw std::invalid_argument("--speed must be 0 or more");
  FaultOptions faults;
  faults.drop = args.GetDouble("drop", 0.0);
  faults.nan = args.GetDouble("nan", 0.0);
  faults.jitter_s = args.GetDouble("jitter", 0.0);
  faults.clock_jump_every = static_cast<int>(args.GetInt("clock-jump-every", 0));
  faults.bad_frame_id = args.GetDouble("bad-frame-id", 0.0);
  faults.seed = static_cast<uint64_t>(args.GetInt("fault-seed", 1));

  ScheduleOptions schedule_options;
  schedule_options.devices = static_cast<int>(args.GetInt("devices", 1));
  schedule_options.trials_per_device = static_cast<int>(args.GetInt("trials", 0));
  schedule_options.stamp_base = dds::WallClockSeconds();
  const auto events = args.Has("recording") ? ScheduleRecording(args.Require("recording"))
                                            : ScheduleTrials(LoadTrials(args), schedule_options);

  dds::DdsParticipant participant(dds::DdsOptionsFromArgs(args));
  dds::TopicWriter<gazecast_msgs::msg::HandsPubSubType> hands(participant, topic::kHands, "hands_writer");
  dds::TopicWriter<gazecast_msgs::msg::GazePubSubType> gaze(participant, topic::kGaze, "gaze_writer");
  dds::TopicWriter<gazecast_msgs::msg::ObjectsPubSubType> objects(participant, topic::kObjects,
                                                                  "objects_writer");

  const auto& stop = StopRequested();
  const auto wait_until = std::chrono::steady_clock::now() +
                          std::chrono::duration<double>(args.GetDouble("wait-for-server", 10.0));
  // Sensor topics are volatile: what is sent before a reader has matched never reaches it.
  const int readers = static_cast<int>(args.GetInt("readers", 1));
  auto matched = [&] {
    return std::min({hands.MatchedReaders(), gaze.MatchedReaders(), objects.MatchedReaders()});
  };
  while (!stop && matched() < readers && std::chrono::steady_clock::now() < wait_until)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (matched() < readers)
    std::fprintf(stderr, "gazecast-player: %d of %d subscriber(s) matched; playing anyway\n", matched(),
                 readers);

  FaultInjector injector(faults);
  uint64_t sent[3] = {0, 0, 0};
  const auto start = std::chrono::steady_clock::now();
  for (const auto& event : events) {
    if (stop) break;
    if (speed > 0)
      std::this_thread::sleep_until(start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                std::chrono::duration<double>(event.at / speed)));
    Message message = event.message;
    if (!injector.Apply(&message)) continue;
    if (auto* h = std::get_if<gazecast_msgs::msg::Hands>(&message))
      sent[0] += hands.Write(*h);
    else if (auto* g = std::get_if<gazecast_msgs::msg::Gaze>(&message))
      sent[1] += gaze.Write(*g);
    else
      sent[2] += objects.Write(std::get<gazecast_msgs::msg::Objects>(message));
  }
  hands.WaitForAcknowledgments(5.0);
  gaze.WaitForAcknowledgments(5.0);
  objects.WaitForAcknowledgments(5.0);
  const auto& f = injector.Counts();
  std::printf(
      "gazecast-player: sent %llu hands, %llu gaze, %llu objects samples for %d device(s) in %.1f s; "
      "faults: "
      "%llu dropped, %llu NaN, %llu jittered, %llu clock jumps, %llu bad frame ids\n",
      static_cast<unsigned long long>(sent[0]), static_cast<unsigned long long>(sent[1]),
      static_cast<unsigned long long>(sent[2]), args.Has("recording") ? 0 : schedule_options.devices,
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
      static_cast<unsigned long long>(f.dropped), static_cast<unsigned long long>(f.nans),
      static_cast<unsigned long long>(f.jittered), static_cast<unsigned long long>(f.clock_jumps),
      static_cast<unsigned long long>(f.bad_frame_ids));
  std::fflush(stdout);
  const auto linger_until =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(args.GetDouble("linger", 0.0));
  while (!stop && std::chrono::steady_clock::now() < linger_until)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  return 0;
}

}  // namespace gazecast::player

int main(int argc, char** argv) {
  return gazecast::RunProgram("gazecast-player", [&] { return gazecast::player::RunPlayer(argc, argv); });
}
