// SideBySideWriter: demo | captured with a caption strip, MJPG AVI through the FFmpeg backend.
// OpenCV 4.6's own MJPEG writer (cv::CAP_OPENCV_MJPEG) corrupts the last bytes of a frame (the
// bottom-right 16x16 block decodes black; opencv/opencv#24171, fixed in 4.9), so it is not used.
#include "tools/report/side_by_side.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

namespace imitfilm::report {

namespace {

constexpr double kMaxFps = 1000.0;
const cv::Scalar kStripColor{40, 40, 40};
const cv::Scalar kCaptionColor{255, 255, 255};
constexpr double kCaptionScale = 0.55;

// Copies `in` (CV_8UC1 or CV_8UC3, any size) into `held` as 640x480 BGR.
bool to_side(const cv::Mat& in, cv::Mat& held, const char* which, std::string& error) {
  if (in.depth() != CV_8U || (in.channels() != 1 && in.channels() != 3)) {
    error = std::string("side-by-side: the ") + which + " frame is not 8-bit grey or BGR (type " +
            std::to_string(in.type()) + ")";
    return false;
  }
  cv::Mat sized;
  if (in.cols != kSideWidthPx || in.rows != kSideHeightPx) {
    cv::resize(in, sized, cv::Size(kSideWidthPx, kSideHeightPx), 0, 0, cv::INTER_AREA);
  } else {
    sized = in;
  }
  if (sized.channels() == 1) {
    cv::cvtColor(sized, held, cv::COLOR_GRAY2BGR);
  } else {
    sized.copyTo(held);
  }
  return true;
}

// Caption text that fits `max_px`: cut with "..." at the end.
std::string fit(const std::string& s, int max_px) {
  int baseline = 0;
  if (cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, kCaptionScale, 1, &baseline).width <= max_px) return s;
  std::string t = s;
  while (!t.empty() &&
         cv::getTextSize(t + "...", cv::FONT_HERSHEY_SIMPLEX, kCaptionScale, 1, &baseline).width > max_px) {
    t.pop_back();
  }
  return t + "...";
}

}  // namespace

bool SideBySideWriter::open(const std::string& path, double fps, std::string& error) {
  if (open_) {
    error = "side-by-side: " + path_ + " is still open; close it first";
    return false;
  }
  if (!std::isfinite(fps) || fps <= 0 || fps > kMaxFps) {
    error = "side-by-side: fps must be in (0, 1000], got " + std::to_string(fps);
    return false;
  }
  bool ok = false;
  try {
    ok = writer_.open(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps,
                      cv::Size(kSideBySideWidthPx, kSideBySideHeightPx), true);
  } catch (const cv::Exception& e) {
    error = "cannot open the side-by-side video " + path + ": " + e.what();
    return false;
  }
  if (!ok || !writer_.isOpened()) {
    error = "cannot open the side-by-side video " + path + " (does the folder exist and is it writable? is the name *.avi?)";
    return false;
  }
  path_ = path;
  demo_held_ = cv::Mat(kSideHeightPx, kSideWidthPx, CV_8UC3, cv::Scalar(0, 0, 0));
  captured_held_ = cv::Mat(kSideHeightPx, kSideWidthPx, CV_8UC3, cv::Scalar(0, 0, 0));
  canvas_ = cv::Mat(kSideBySideHeightPx, kSideBySideWidthPx, CV_8UC3, kStripColor);
  frames_ = 0;
  open_ = true;
  return true;
}

bool SideBySideWriter::add(const cv::Mat* demo, const cv::Mat* captured, const std::string& demo_caption,
                           const std::string& captured_caption, double t_s, std::string& error) {
  if (!open_) {
    error = "side-by-side: add() before open()";
    return false;
  }
  // Both sides are checked before either is taken, so a refused call changes nothing.
  for (const cv::Mat* m : {demo, captured}) {
    if (m != nullptr && !m->empty() && (m->depth() != CV_8U || (m->channels() != 1 && m->channels() != 3))) {
      error = std::string("side-by-side: the ") + (m == demo ? "demo" : "captured") +
              " frame is not 8-bit grey or BGR (type " + std::to_string(m->type()) + ")";
      return false;
    }
  }
  if (demo != nullptr && !demo->empty() && !to_side(*demo, demo_held_, "demo", error)) return false;
  if (captured != nullptr && !captured->empty() && !to_side(*captured, captured_held_, "captured", error)) return false;

  canvas_.setTo(kStripColor);
  demo_held_.copyTo(canvas_(cv::Rect(0, kCaptionHeightPx, kSideWidthPx, kSideHeightPx)));
  captured_held_.copyTo(canvas_(cv::Rect(kSideWidthPx, kCaptionHeightPx, kSideWidthPx, kSideHeightPx)));
  cv::line(canvas_, {kSideWidthPx, 0}, {kSideWidthPx, kSideBySideHeightPx - 1}, kStripColor, 2);

  char tbuf[48];
  if (std::isfinite(t_s)) {
    std::snprintf(tbuf, sizeof tbuf, "t = %.2f s", t_s);
  } else {
    std::snprintf(tbuf, sizeof tbuf, "t = ?");
  }
  int baseline = 0;
  const int tw = cv::getTextSize(tbuf, cv::FONT_HERSHEY_SIMPLEX, kCaptionScale, 1, &baseline).width;
  const int text_y = kCaptionHeightPx / 2 + 6;
  // Each caption over its own half, the time at the right end of the strip; a caption is cut with
  // "..." where it would run into the next text.
  cv::putText(canvas_, fit("demo: " + demo_caption, kSideWidthPx - 20), {10, text_y}, cv::FONT_HERSHEY_SIMPLEX,
              kCaptionScale, kCaptionColor, 1, cv::LINE_AA);
  cv::putText(canvas_, fit("captured: " + captured_caption, kSideWidthPx - tw - 40), {kSideWidthPx + 10, text_y},
              cv::FONT_HERSHEY_SIMPLEX, kCaptionScale, kCaptionColor, 1, cv::LINE_AA);
  cv::putText(canvas_, tbuf, {kSideBySideWidthPx - tw - 10, text_y}, cv::FONT_HERSHEY_SIMPLEX, kCaptionScale,
              cv::Scalar(120, 220, 255), 1, cv::LINE_AA);
  try {
    writer_.write(canvas_);
  } catch (const cv::Exception& e) {
    error = "cannot write a frame of " + path_ + ": " + e.what();
    return false;
  }
  ++frames_;
  return true;
}

bool SideBySideWriter::close(std::string& error) {
  if (!open_) {
    error = "side-by-side: close() without open()";
    return false;
  }
  writer_.release();
  open_ = false;
  std::error_code ec;
  const auto size = std::filesystem::file_size(path_, ec);
  if (ec || size == 0) {
    error = "the side-by-side video " + path_ + " was not written" + (ec ? ": " + ec.message() : " (empty file)");
    return false;
  }
  return true;
}

int SideBySideWriter::frames() const { return frames_; }

}  // namespace imitfilm::report
