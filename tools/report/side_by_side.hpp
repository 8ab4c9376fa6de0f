// The side-by-side video: demo | captured, 1280 x 528 (a 48 px caption strip on top with both
// captions and the time, then two 640 x 480 halves), MJPG in AVI through OpenCV's FFmpeg backend.
// Host only. Requirements REP-009..REP-011 in README.md.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <string>

namespace imitfilm::report {

inline constexpr int kSideWidthPx = 640;
inline constexpr int kSideHeightPx = 480;
inline constexpr int kCaptionHeightPx = 48;  // 480 + 48 = 528 = 33 x 16: whole JPEG MCU rows
inline constexpr int kSideBySideWidthPx = 2 * kSideWidthPx;                     // 1280
inline constexpr int kSideBySideHeightPx = kSideHeightPx + kCaptionHeightPx;    // 528

// Greyscale input frames (CV_8UC1 640x480; other sizes are resized; CV_8UC3 BGR is accepted too),
// colour output.
class SideBySideWriter {
 public:
  bool open(const std::string& path, double fps, std::string& error);
  // nullptr (or an empty Mat) for a side that has no frame at this time: drawn as the last frame
  // held, or black before the first.
  bool add(const cv::Mat* demo, const cv::Mat* captured, const std::string& demo_caption,
           const std::string& captured_caption, double t_s, std::string& error);
  bool close(std::string& error);
  int frames() const;

 private:
  cv::VideoWriter writer_;
  std::string path_;
  cv::Mat demo_held_, captured_held_;  // CV_8UC3 640x480, black until the first frame
  cv::Mat canvas_;                     // CV_8UC3 1280x520
  int frames_ = 0;
  bool open_ = false;
};

}  // namespace imitfilm::report
