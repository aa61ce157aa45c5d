// The files of one device: DIR/<device>/frame_00001.png ... and DIR/<device>.mp4 (or .avi).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "top_view_renderer.hpp"
#include "video_file.hpp"

namespace gazecast::viz {

struct DeviceOutputOptions {
  std::filesystem::path out_dir;
  bool video = true;
  double video_fps = 15.0;
};

class DeviceOutput {
 public:
  DeviceOutput(const std::string& device_id, const DeviceOutputOptions& options);

  // Writes the next PNG and video frame; throws std::runtime_error if the PNG cannot be written.
  void Write(const cv::Mat& image);
  // Finishes the video; returns its path, or an empty one when there is none.
  std::filesystem::path Finish();

  int Frames() const { return frames_; }
  const std::filesystem::path& FrameDir() const { return frame_dir_; }
  // The view extent only grows, so the video's scale stays put while a device's scene is unchanged.
  ViewExtent& Extent() { return extent_; }
  // What the video writer had to say on opening (a fallback, a failure), once.
  std::optional<std::string> TakeVideoNote();

 private:
  DeviceOutputOptions options_;
  std::filesystem::path frame_dir_;
  std::filesystem::path video_stem_;
  VideoFile video_;
  bool video_tried_ = false;
  std::optional<std::string> video_note_;
  ViewExtent extent_;
  int frames_ = 0;
};

// A device id as a file name: anything but letters, digits, '-', '_' and '.' becomes '_'.
std::string FileNameFor(const std::string& device_id);

}  // namespace gazecast::viz
