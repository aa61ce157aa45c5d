#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "device_output.hpp"
#include "gazecast/cli/dds_options.hpp"
#include "gazecast/cli/program.hpp"
#include "gazecast/cli/stop_signals.hpp"
#include "gazecast/dds/endpoints.hpp"
#include "gazecast/dds/topics.hpp"
#include "gazecast_msgs/msg/ForecastPubSubTypes.h"
#include "gazecast_msgs/msg/GazePubSubTypes.h"
#include "gazecast_msgs/msg/HandsPubSubTypes.h"
#include "gazecast_msgs/msg/ObjectsPubSubTypes.h"
#include "scene_state.hpp"
#include "top_view_renderer.hpp"

namespace {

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

// "WxH", e.g. 1000x820.
cv::Size ParseSize(const std::string& text) {
  int width = 0, height = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &width, &x, &height, &rest) != 3 || x != 'x' || width < 320 ||
      height < 240 || width > 8000 || height > 8000)
    throw std::invalid_argument("expected WxH with W >= 320, H >= 240 (at most 8000), got '" + text + "'");
  return {width, height};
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

int Run(const VizOptions& options) {
  const auto& stop = gazecast::cli::StopRequested();

  gazecast::viz::SceneState state({options.every, options.render.trail_seconds});
  Renderer renderer(options);
  using gazecast::dds::TopicReader;
  gazecast::dds::DdsParticipant participant(options.dds);
  TopicReader<gazecast_msgs::msg::HandsPubSubType> hands(
      participant, gazecast::topic::kHands, "hands_reader",
      [&](const auto& m, const auto&) { state.OnHands(m); });
  TopicReader<gazecast_msgs::msg::GazePubSubType> gaze(participant, gazecast::topic::kGaze, "gaze_reader",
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
    for (const auto& snapshot : state.TakePending(std::chrono::milliseconds(100))) renderer.Render(snapshot);
    if (stop) break;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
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
}

}  // namespace

int main(int argc, char** argv) {
  VizOptions o;
  std::string size;
  bool no_video = false;
  CLI::App app{
      "Subscribes rt/gazecast/{hands,gaze,objects,forecast} and draws the paper's Figure 5 for each "
      "forecast: a top view of the table with the objects, the gaze point, the observed palm trails, the "
      "predicted palm positions (right hand red, left blue) and the predicted target in its zone. "
      "Headless; no window is opened. Prints one summary line listing the files written.",
      "gazecast-viz"};
  app.add_option("--out", o.out_dir, "DIR/<device>/frame_00001.png ... and DIR/<device>.mp4")
      ->capture_default_str();
  gazecast::cli::AddDdsOptions(app, &o.dds, "viz");
  app.add_option("--every", o.every, "render every Nth forecast of each device")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--duration", o.duration_s, "stop after S seconds (0: until SIGINT or SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--until-idle", o.until_idle_s, "stop S seconds after the last forecast (once one arrived)")
      ->check(CLI::NonNegativeNumber);
  auto* video =
      app.add_flag("--video", "write DIR/<device>.mp4 at exit (the default); falls back to .avi (MJPG)");
  app.add_flag("--no-video", no_video, "PNG frames only")->excludes(video);
  app.add_option("--fps", o.fps, "video frame rate; default 15 / --every (the server's forecast rate)")
      ->check(CLI::Range(0.001, 240.0));
  app.add_option("--zone-radius", o.render.zone_radius, "target zone radius (m)")
      ->check(CLI::Range(0.001, 0.999))
      ->capture_default_str();
  app.add_option("--trail", o.render.trail_seconds, "observed palm history shown (s)")
      ->check(CLI::Range(0.001, 30.0))
      ->capture_default_str();
  app.add_option("--size", size, "picture size in pixels, WxH (default 1000x820)")
      ->check(CLI::Validator(
          [](std::string& text) {
            try {
              ParseSize(text);
              return std::string();
            } catch (const std::invalid_argument& e) {
              return std::string(e.what());
            }
          },
          "WxH"));
  return gazecast::cli::RunProgram(app, argc, argv, [&] {
    o.video = !no_video;
    if (o.fps <= 0) o.fps = 15.0 / o.every;
    if (!size.empty()) o.render.image_size = ParseSize(size);
    return Run(o);
  });
}
