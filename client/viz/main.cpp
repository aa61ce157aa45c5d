#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "device_output.hpp"
#include "gazecast/cli_args.hpp"
#include "gazecast/dds/endpoints.hpp"
#include "gazecast/dds/topics.hpp"
#include "gazecast/stop_signals.hpp"
#include "gazecast_msgs/msg/ForecastPubSubTypes.h"
#include "gazecast_msgs/msg/GazePubSubTypes.h"
#include "gazecast_msgs/msg/HandsPubSubTypes.h"
#include "gazecast_msgs/msg/ObjectsPubSubTypes.h"
#include "scene_state.hpp"
#include "top_view_renderer.hpp"

namespace {

constexpr const char* kUsage =
    "usage: gazecast-viz [--out DIR] [--qos FILE] [--domain N] [--every N] [--duration S] [--until-idle S]\n"
    "                    [--video|--no-video] [--fps F] [--zone-radius M] [--trail S] [--size WxH]\n"
    "Subscribes rt/gazecast/{hands,gaze,objects,forecast} and draws the paper's Figure 5 for each forecast: "
    "a top\n"
    "view of the table with the objects, the gaze point, the observed palm trails, the predicted palm "
    "positions\n"
    "(right hand red, left blue) and the predicted target in its zone. Headless; no window is opened.\n"
    "  --out DIR         DIR/<device>/frame_00001.png ... and DIR/<device>.mp4; default: viz\n"
    "  --qos FILE        Fast DDS XML profiles; default: $FASTRTPS_DEFAULT_PROFILES_FILE, else "
    "config/gazecast_qos.xml\n"
    "  --domain N        DDS domain id; default 0\n"
    "  --every N         render every Nth forecast of each device; default 1\n"
    "  --duration S      stop after S seconds; default: run until SIGINT or SIGTERM\n"
    "  --until-idle S    stop S seconds after the last forecast (once one arrived)\n"
    "  --video           write DIR/<device>.mp4 at exit (the default); falls back to .avi (MJPG)\n"
    "  --no-video        PNG frames only\n"
    "  --fps F           video frame rate; default 15 / N (the server's forecast rate at its defaults)\n"
    "  --zone-radius M   target zone radius, m; default 0.08\n"
    "  --trail S         observed palm history shown, s; default 1.5\n"
    "  --size WxH        picture size in pixels; default 1000x820\n"
    "Prints one summary line listing the files written.\n";

struct VizOptions {
  std::filesystem::path out_dir = "viz";
  gazecast::dds::DdsOptions dds;
  int every = 1;
  double duration_s = 0.0;  // 0: no limit
  double until_idle_s = 0.0;
  bool video = true;
  double fps = 0.0;
  gazecast::viz::RenderOptions render;
};

cv::Size ParseSize(const std::string& text) {
  int width = 0, height = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &width, &x, &height, &rest) != 3 || x != 'x' || width < 320 ||
      height < 240 || width > 8000 || height > 8000)
    throw std::invalid_argument("--size expects WxH with W >= 320, H >= 240 (at most 8000), got '" + text +
                                "'");
  return {width, height};
}

VizOptions ParseOptions(const gazecast::Args& args) {
  VizOptions o;
  o.out_dir = args.Get("out", o.out_dir.string());
  o.dds = gazecast::dds::DdsOptionsFromArgs(args);
  o.every = static_cast<int>(args.GetInt("every", 1));
  if (o.every < 1) throw std::invalid_argument("--every must be at least 1");
  o.duration_s = args.GetDouble("duration", 0.0);
  if (o.duration_s < 0) throw std::invalid_argument("--duration must not be negative");
  o.until_idle_s = args.GetDouble("until-idle", 0.0);
  if (o.until_idle_s < 0) throw std::invalid_argument("--until-idle must not be negative");
  if (args.Has("video") && args.Has("no-video"))
    throw std::invalid_argument("--video and --no-video exclude each other");
  o.video = !args.Has("no-video");
  o.fps = args.GetDouble("fps", 15.0 / o.every);
  if (!(o.fps > 0 && o.fps <= 240)) throw std::invalid_argument("--fps must be in (0, 240]");
  o.render.zone_radius = args.GetDouble("zone-radius", 0.08);
  if (!(o.render.zone_radius > 0 && o.render.zone_radius < 1))
    throw std::invalid_argument("--zone-radius must be in (0, 1) m");
  o.render.trail_seconds = args.GetDouble("trail", 1.5);
  if (!(o.render.trail_seconds > 0 && o.render.trail_seconds <= 30))
    throw std::invalid_argument("--trail must be in (0, 30] s");
  if (args.Has("size")) o.render.image_size = ParseSize(args.Require("size"));
  return o;
}

// Renders and writes the snapshots, each device into its own files.
class Renderer {
 public:
  explicit Renderer(const VizOptions& options) : options_(options) {}

  void Render(const gazecast::viz::VizSnapshot& snapshot) {
    auto& output = outputs_[snapshot.device_id];
    if (!output) {
      output = std::make_unique<gazecast::viz::DeviceOutput>(
          snapshot.device_id,
          gazecast::viz::DeviceOutputOptions{options_.out_dir, options_.video, options_.fps});
      std::fprintf(stderr, "gazecast-viz: device '%s' -> %s\n", snapshot.device_id.c_str(),
                   output->FrameDir().string().c_str());
    }
    output->Extent() = gazecast::viz::FitExtent(snapshot, output->Extent());
    gazecast::viz::RenderOptions render = options_.render;
    render.extent = output->Extent();
    output->Write(gazecast::viz::RenderTopView(snapshot, render));
    if (auto note = output->TakeVideoNote()) std::fprintf(stderr, "gazecast-viz: %s\n", note->c_str());
  }

  // Finishes the videos and returns the summary of what was written.
  std::string Finish() {
    std::string files;
    int frames = 0;
    for (auto& [device, output] : outputs_) {
      frames += output->Frames();
      char range[64];
      std::snprintf(range, sizeof range, "/frame_00001.png..frame_%05d.png", output->Frames());
      files += (files.empty() ? "" : ", ") + output->FrameDir().string() + range;
      const auto video = output->Finish();
      if (!video.empty()) files += ", " + video.string();
    }
    if (outputs_.empty()) return "no forecast rendered, nothing written";
    return std::to_string(frames) + " frames for " + std::to_string(outputs_.size()) + " device(s)" +
           (files.empty() ? "" : ": " + files);
  }

 private:
  VizOptions options_;
  std::map<std::string, std::unique_ptr<gazecast::viz::DeviceOutput>> outputs_;
};

}  // namespace

int main(int argc, char** argv) {
  return gazecast::RunProgram("gazecast-viz", [&] {
    const gazecast::Args args(
        argc, argv,
        {"qos", "domain", "out", "every", "duration", "until-idle", "fps", "zone-radius", "trail", "size"},
        {"help", "video", "no-video"});
    if (args.Has("help")) {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (!args.Positional().empty())
      throw std::invalid_argument("unexpected argument '" + args.Positional()[0] + "'");
    const VizOptions options = ParseOptions(args);
    const auto& stop = gazecast::StopRequested();

    gazecast::viz::SceneState state({options.every, options.render.trail_seconds});
    Renderer renderer(options);
    using gazecast::dds::TopicReader;
    gazecast::dds::DdsParticipant participant(options.dds);
    TopicReader<gazecast_msgs::msg::HandsPubSubType> hands(
        participant, gazecast::topic::kHands, "hands_reader",
        [&](const auto& m, const auto&) { state.OnHands(m); });
    TopicReader<gazecast_msgs::msg::GazePubSubType> gaze(
        participant, gazecast::topic::kGaze, "gaze_reader",
        [&](const auto& m, const auto&) { state.OnGaze(m); });
    TopicReader<gazecast_msgs::msg::ObjectsPubSubType> objects(
        participant, gazecast::topic::kObjects, "objects_reader",
        [&](const auto& m, const auto&) { state.OnObjects(m); });
    TopicReader<gazecast_msgs::msg::ForecastPubSubType> forecasts(
        participant, gazecast::topic::kForecast, "forecast_reader",
        [&](const auto& m, const auto&) { state.OnForecast(m); });
    std::fprintf(stderr, "gazecast-viz: domain %d, writing to %s/\n", options.dds.domain_id,
                 options.out_dir.string().c_str());

    const auto started = std::chrono::steady_clock::now();
    const char* reason = "stop signal";
    while (true) {
      for (const auto& snapshot : state.TakePending(std::chrono::milliseconds(100)))
        renderer.Render(snapshot);
      if (stop) break;
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      if (options.duration_s > 0 && elapsed >= options.duration_s) {
        reason = "duration reached";
        break;
      }
      if (options.until_idle_s > 0 && state.AnyForecast() &&
          state.SecondsSinceLastForecast() >= options.until_idle_s) {
        reason = "idle";
        break;
      }
    }
    for (const auto& snapshot : state.TakePending(std::chrono::milliseconds(0))) renderer.Render(snapshot);

    const auto counters = state.Counters();
    const std::string written = renderer.Finish();
    std::printf(
        "gazecast-viz: stopped (%s); %llu forecasts received, %llu rendering dropped, %llu rejected; %s\n",
        reason, static_cast<unsigned long long>(counters.forecasts),
        static_cast<unsigned long long>(counters.render_dropped),
        static_cast<unsigned long long>(counters.rejected), written.c_str());
    return 0;
  });
}
