#include "tools/imitation/demo_video.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "tools/imitation/style_extract.hpp"

namespace imitfilm::imitation {

namespace {
constexpr int kModelWidth = 640, kModelHeight = 480;
constexpr int kMaxSourceFrames = 1000000;  // bounds the read loop (over 9 h at 30 fps)
// A rate this close below 4 fps (a file stating 3.99) still gives a frame each quarter second.
constexpr double kFpsSlack = 0.05;

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}
}  // namespace

void DemoVideo::to_model_box(const double s[4], double m[4]) const {
  const double kx = kModelWidth / crop_w, ky = kModelHeight / crop_h;
  m[0] = (s[0] - crop_x) * kx;
  m[1] = (s[1] - crop_y) * ky;
  m[2] = s[2] * kx;
  m[3] = s[3] * ky;
}

DemoVideo read_demo_video(const std::string& path) {
  // Checked before OpenCV sees it: its backends print their own warnings for a missing file first.
  if (::access(path.c_str(), R_OK) != 0) {
    throw std::runtime_error("cannot read the video '" + path + "': " + std::strerror(errno));
  }
  cv::VideoCapture cap(path);
  if (!cap.isOpened()) throw std::runtime_error("cannot read the video '" + path + "' (missing, or a format OpenCV cannot decode)");
  DemoVideo v;
  const double stated = cap.get(cv::CAP_PROP_FPS);
  v.source_fps = std::isfinite(stated) && stated > 0.0 ? stated : 0.0;
  const double fps = v.source_fps > 0.0 ? v.source_fps : kModelFps;
  if (fps < kModelFps - kFpsSlack) {
    throw std::runtime_error("the video has " + number(fps) + " frames per second; the models need at least " +
                             number(kModelFps) + " (one frame each quarter second): give it at 4 fps or more");
  }
  cv::Mat bgr, grey, part;
  long long next = 0;  // the source frame nearest the next quarter second
  long long taken = 0;
  for (int i = 0; i < kMaxSourceFrames && cap.grab(); ++i) {
    ++v.source_frames;
    if (i != next) continue;
    if (!cap.retrieve(bgr) || bgr.empty()) throw std::runtime_error("frame " + std::to_string(i) + " of '" + path + "' cannot be decoded");
    if (taken == 0) {
      v.source_width = bgr.cols;
      v.source_height = bgr.rows;
      // The centre 4:3 part (integer pixels, so every frame is cut alike).
      const long long w = bgr.cols, h = bgr.rows;
      const long long cw = w * 3 > h * 4 ? h * 4 / 3 : w, ch = w * 3 > h * 4 ? h : w * 3 / 4;
      v.crop_w = static_cast<double>(cw);
      v.crop_h = static_cast<double>(ch);
      v.crop_x = static_cast<double>((w - cw) / 2);
      v.crop_y = static_cast<double>((h - ch) / 2);
      if (cw < kMinSourceWidth || ch < kMinSourceHeight) {
        throw std::runtime_error("the video is " + std::to_string(w) + "x" + std::to_string(h) + "; its 4:3 part must be at least " +
                                 std::to_string(kMinSourceWidth) + "x" + std::to_string(kMinSourceHeight) + " pixels");
      }
    } else if (bgr.cols != v.source_width || bgr.rows != v.source_height) {
      throw std::runtime_error("frame " + std::to_string(i) + " of '" + path + "' is " + std::to_string(bgr.cols) + "x" +
                               std::to_string(bgr.rows) + ", the first was " + std::to_string(v.source_width) + "x" +
                               std::to_string(v.source_height) + ": a demo keeps one picture size");
    }
    if (bgr.channels() == 3) {
      cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    } else if (bgr.channels() == 1) {
      grey = bgr;
    } else {
      throw std::runtime_error("the video's frames have " + std::to_string(bgr.channels()) + " channels; colour or grey frames are read");
    }
    part = grey(cv::Rect(static_cast<int>(v.crop_x), static_cast<int>(v.crop_y), static_cast<int>(v.crop_w), static_cast<int>(v.crop_h)));
    cv::Mat out;
    if (part.cols == kModelWidth && part.rows == kModelHeight) {
      out = part.clone();
    } else {
      // Area averaging when shrinking (no aliasing of the ground's texture), bilinear when enlarging.
      cv::resize(part, out, cv::Size(kModelWidth, kModelHeight), 0, 0, part.cols > kModelWidth ? cv::INTER_AREA : cv::INTER_LINEAR);
    }
    v.frames.push_back(out);
    ++taken;
    next = std::llround(static_cast<double>(taken) * fps / kModelFps);
  }
  if (v.frames.empty()) throw std::runtime_error("the video '" + path + "' has no frames OpenCV can decode");
  return v;
}

void demo_box_in_model_picture(const DemoVideo& video, const double s[4], double m[4]) {
  const bool finite = std::isfinite(s[0]) && std::isfinite(s[1]) && std::isfinite(s[2]) && std::isfinite(s[3]);
  const bool in_part = finite && s[0] >= video.crop_x && s[1] >= video.crop_y && s[0] + s[2] <= video.crop_x + video.crop_w &&
                       s[1] + s[3] <= video.crop_y + video.crop_h;
  video.to_model_box(s, m);
  if (in_part && demo_box_fits(m)) return;
  char why[320];
  const bool whole = video.crop_w == video.source_width && video.crop_h == video.source_height;
  if (!in_part && whole) {
    std::snprintf(why, sizeof why, "the box %g,%g,%g,%g does not lie inside the %dx%d image", s[0], s[1], s[2], s[3],
                  video.source_width, video.source_height);
  } else if (!in_part) {
    std::snprintf(why, sizeof why,
                  "the box %g,%g,%g,%g does not lie inside the centre 4:3 part of the %dx%d video that the models see "
                  "(x %g..%g, y %g..%g)",
                  s[0], s[1], s[2], s[3], video.source_width, video.source_height, video.crop_x, video.crop_x + video.crop_w,
                  video.crop_y, video.crop_y + video.crop_h);
  } else {
    std::snprintf(why, sizeof why, "the box %g,%g,%g,%g is under %g px wide or high once the video is scaled to 640x480", s[0],
                  s[1], s[2], s[3], kMinDemoBoxPx);
  }
  throw std::runtime_error(why);
}

}  // namespace imitfilm::imitation
