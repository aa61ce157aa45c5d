// gazecast-player: plays grasp trials as live sensor streams (hands, gaze, objects) for N devices.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

#include "fault_injector.hpp"
#include "gazecast/cli/dds_options.hpp"
#include "gazecast/cli/program.hpp"
#include "gazecast/cli/stop_signals.hpp"
#include "gazecast/core/trial_io.hpp"
#include "gazecast/data/synth/generator.hpp"
#include "gazecast/dds/endpoints.hpp"
#include "gazecast/dds/topics.hpp"
#include "gazecast_msgs/msg/GazePubSubTypes.h"
#include "gazecast_msgs/msg/HandsPubSubTypes.h"
#include "gazecast_msgs/msg/ObjectsPubSubTypes.h"
#include "schedule.hpp"

namespace gazecast::player {
namespace {

struct PlayerArgs {
  std::string data, recording;
  int synth_subjects = 0;
  uint64_t seed = 1;
  double speed = 1.0, wait_for_server = 10.0, linger = 0.0;
  int readers = 1;
  ScheduleOptions schedule;
  FaultOptions faults;
  dds::DdsOptions dds;
};

std::vector<Trial> LoadTrials(const PlayerArgs& a) {
  if (!a.data.empty()) return LoadDataset(a.data);
  synth::SynthOptions options;
  options.seed = a.seed;
  std::vector<Trial> trials;
  for (int s = 0; s < a.synth_subjects; ++s)
    for (auto& t : synth::GenerateSubject(s, options)) trials.push_back(std::move(t));
  return trials;
}

int Play(PlayerArgs a) {
  a.schedule.stamp_base = dds::WallClockSeconds();
  const bool recording = !a.recording.empty();
  const auto events = recording ? ScheduleRecording(a.recording) : ScheduleTrials(LoadTrials(a), a.schedule);

  dds::DdsParticipant participant(a.dds);
  dds::TopicWriter<gazecast_msgs::msg::HandsPubSubType> hands(participant, topic::kHands, "hands_writer");
  dds::TopicWriter<gazecast_msgs::msg::GazePubSubType> gaze(participant, topic::kGaze, "gaze_writer");
  dds::TopicWriter<gazecast_msgs::msg::ObjectsPubSubType> objects(participant, topic::kObjects,
                                                                  "objects_writer");

  const auto& stop = cli::StopRequested();
  const auto wait_until = std::chrono::steady_clock::now() + std::chrono::duration<double>(a.wait_for_server);
  // Sensor topics are volatile: what is sent before a reader has matched never reaches it.
  auto matched = [&] {
    return std::min({hands.MatchedReaders(), gaze.MatchedReaders(), objects.MatchedReaders()});
  };
  const auto wait_start = std::chrono::steady_clock::now();
  while (!stop && matched() < a.readers && std::chrono::steady_clock::now() < wait_until)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - wait_start).count();
  if (matched() < a.readers)
    std::fprintf(stderr, "gazecast-player: %d of %d subscriber(s) matched in %.1f s; playing anyway\n",
                 matched(), a.readers, waited);
  else if (a.readers > 0)
    std::fprintf(stderr, "gazecast-player: %d subscriber(s) matched in %.1f s\n", matched(), waited);

  FaultInjector injector(a.faults);
  uint64_t sent[3] = {0, 0, 0};
  auto send = [&](const Event& event) {
    Message message = event.message;
    if (!injector.Apply(&message)) return;
    if (auto* h = std::get_if<gazecast_msgs::msg::Hands>(&message))
      sent[0] += hands.Write(*h);
    else if (auto* g = std::get_if<gazecast_msgs::msg::Gaze>(&message))
      sent[1] += gaze.Write(*g);
    else
      sent[2] += objects.Write(std::get<gazecast_msgs::msg::Objects>(message));
  };
  // A reader's side matches later than the writer's, and a volatile reader drops what arrives before. So the
  // scenes that open the schedule go first, and play starts once every matched reader acknowledged them: a
  // participant that acknowledged the objects writer has matched the hands and gaze writers too, which were
  // announced to it before that one.
  size_t first = 0;
  while (first < events.size() && events[first].at <= events.front().at &&
         std::holds_alternative<gazecast_msgs::msg::Objects>(events[first].message))
    send(events[first++]);
  if (first > 0 && a.readers > 0) {
    const double left = std::chrono::duration<double>(wait_until - std::chrono::steady_clock::now()).count();
    if (!objects.WaitForAcknowledgments(std::max(left, 1.0)))
      std::fprintf(stderr, "gazecast-player: the scenes were not acknowledged; playing anyway\n");
  }
  const auto start = std::chrono::steady_clock::now();
  for (size_t i = first; i < events.size() && !stop; ++i) {
    if (a.speed > 0)
      std::this_thread::sleep_until(start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                std::chrono::duration<double>(events[i].at / a.speed)));
    send(events[i]);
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
      static_cast<unsigned long long>(sent[2]), recording ? 0 : a.schedule.devices,
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
      static_cast<unsigned long long>(f.dropped), static_cast<unsigned long long>(f.nans),
      static_cast<unsigned long long>(f.jittered), static_cast<unsigned long long>(f.clock_jumps),
      static_cast<unsigned long long>(f.bad_frame_ids));
  std::fflush(stdout);
  const auto linger_until = std::chrono::steady_clock::now() + std::chrono::duration<double>(a.linger);
  while (!stop && std::chrono::steady_clock::now() < linger_until)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  return 0;
}

}  // namespace

}  // namespace gazecast::player

int main(int argc, char** argv) {
  using namespace gazecast;
  player::PlayerArgs a;
  CLI::App app{"Plays trials as live streams on rt/gazecast/{hands,gaze,objects}.", "gazecast-player"};
  auto* source = app.add_option_group("source", "what to play");
  source->add_option("--data", a.data, "a data set folder of *.trial.json")->check(CLI::ExistingDirectory);
  source->add_option("--synth-subjects", a.synth_subjects, "synthetic subjects generated on the fly")
      ->check(CLI::Range(1, 99));
  source
      ->add_option("--recording", a.recording,
                   "a gazecast-logger recording, replayed with its own timing and stamps")
      ->check(CLI::ExistingFile);
  source->require_option(1);
  app.add_option("--seed", a.seed, "seed of the synthetic subjects")->capture_default_str();
  app.add_option("--devices", a.schedule.devices, "play as N devices at once (glasses-01 ..)")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  app.add_option("--device-prefix", a.schedule.device_prefix, "device ids are PREFIX01, PREFIX02, ..")
      ->check([](const std::string& prefix) {
        return prefix.empty() ? std::string("must not be empty") : std::string();
      })
      ->capture_default_str();
  app.add_option("--trials", a.schedule.trials_per_device, "at most K trials per device (0: all)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--start-spread", a.schedule.start_spread_s,
                 "device i starts i/N of S s late (S = a frame period spreads the camera ticks evenly)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--speed", a.speed, "1 = real time, 4 = four times faster, 0 = as fast as possible")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--wait-for-server", a.wait_for_server, "wait up to S s for the subscribers before playing")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--readers", a.readers, "subscribers to wait for on every sensor topic")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--linger", a.linger, "stay S s after playing, keeping the scenes for late joiners")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cli::AddDdsOptions(app, &a.dds, "sensor");
  auto* faults = app.add_option_group("faults", "deliberate sensor faults, for tests");
  faults->add_option("--drop", a.faults.drop, "chance a hands or gaze sample is not sent")
      ->check(CLI::Range(0.0, 1.0));
  faults->add_option("--nan", a.faults.nan, "chance a hands sample carries a NaN joint")
      ->check(CLI::Range(0.0, 1.0));
  faults->add_option("--jitter", a.faults.jitter_s, "standard deviation of noise added to stamps (s)")
      ->check(CLI::NonNegativeNumber);
  faults
      ->add_option("--clock-jump-every", a.faults.clock_jump_every,
                   "every K hands frames a device's clock jumps 30 s forward")
      ->check(CLI::NonNegativeNumber);
  faults->add_option("--bad-frame-id", a.faults.bad_frame_id, "chance a sample names an unknown frame id")
      ->check(CLI::Range(0.0, 1.0));
  faults->add_option("--fault-seed", a.faults.seed, "seed of the faults");
  return cli::RunProgram(app, argc, argv, [&] { return player::Play(a); });
}
