#include "video_file.hpp"

#include <system_error>

namespace gazecast::viz {

bool VideoFile::Open(const std::filesystem::path& stem, const cv::Size& frame_size, double fps,
                     std::string* note) {
  frame_size_ = frame_size;
  frames_ = 0;
  std::filesystem::path mp4 = stem;
  mp4 += ".mp4";
  if (writer_.open(mp4.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, frame_size)) {
    path_ = mp4;
    return true;
  }
  std::error_code ignored;
  std::filesystem::remove(mp4, ignored);
  std::filesystem::path avi = stem;
  avi += ".avi";
  if (writer_.open(avi.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, frame_size)) {
    path_ = avi;
    if (note)
      *note = "the OpenCV video backend cannot write " + mp4.string() + " (mp4v); writing " + avi.string() +
              " (MJPG) instead";
    return true;
  }
  if (note)
    *note = "the OpenCV video backend can write neither " + mp4.string() + " (mp4v) nor " + avi.string() +
            " (MJPG); no video";
  return false;
}

void VideoFile::Write(const cv::Mat& frame) {
  if (!writer_.isOpened() || frame.size() != frame_size_) return;
  writer_.write(frame);
  ++frames_;
}

std::filesystem::path VideoFile::Close() {
  if (!writer_.isOpened()) return {};
  writer_.release();
  if (frames_ > 0) return path_;
  std::error_code ignored;
  std::filesystem::remove(path_, ignored);
  return {};
}

}  // namespace gazecast::viz
