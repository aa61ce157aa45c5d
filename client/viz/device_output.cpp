#include "device_output.hpp"

#include <cctype>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

namespace gazecast::viz {

std::string FileNameFor(const std::string& device_id) {
  std::string name = device_id.empty() ? "unnamed" : device_id;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  if (name == "." || name == "..") name = "_";
  return name;
}

DeviceOutput::DeviceOutput(const std::string& device_id, const DeviceOutputOptions& options)
    : options_(options),
      frame_dir_(options.out_dir / FileNameFor(device_id)),
      video_stem_(options.out_dir / FileNameFor(device_id)) {
  std::filesystem::create_directories(frame_dir_);
}

void DeviceOutput::Write(const cv::Mat& image) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", frames_ + 1);
  const std::filesystem::path png = frame_dir_ / name;
  if (!cv::imwrite(png.string(), image)) throw std::runtime_error("cannot write " + png.string());
  ++frames_;
  if (!options_.video) return;
  if (!video_tried_) {
    video_tried_ = true;
    std::string note;
    video_.Open(video_stem_, image.size(), options_.video_fps, &note);
    if (!note.empty()) video_note_ = note;
  }
  video_.Write(image);
}

std::filesystem::path DeviceOutput::Finish() {
  return video_.Close();
}

std::optional<std::string> DeviceOutput::TakeVideoNote() {
  std::optional<std::string> note;
  note.swap(video_note_);
  return note;
}

}  // namespace gazecast::viz
