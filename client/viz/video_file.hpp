// One video of rendered frames: MP4 (fourcc mp4v) when the OpenCV backend can write it, else AVI (MJPG).
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <string>

namespace gazecast::viz {

class VideoFile {
 public:
  // Opens `stem`.mp4, or `stem`.avi if that fails; `note` says which and why. False if neither opens.
  bool Open(const std::filesystem::path& stem, const cv::Size& frame_size, double fps, std::string* note);
  bool IsOpen() const { return writer_.isOpened(); }
  void Write(const cv::Mat& frame);
  // Finishes the file; returns its path, or an empty one if nothing was written.
  std::filesystem::path Close();
  int Frames() const { return frames_; }

 private:
  cv::VideoWriter writer_;
  std::filesystem::path path_;
  cv::Size frame_size_;
  int frames_ = 0;
};

}  // namespace gazecast::viz
