#include "tools/imitation/demo_detections.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "tools/imitation/style_extract.hpp"

namespace imitfilm::imitation {

namespace {
// Five comma-separated numbers and nothing else; false otherwise.
bool parse_line(const std::string& line, double v[5]) {
  const char* p = line.c_str();
  for (int i = 0; i < 5; ++i) {
    char* end = nullptr;
    errno = 0;
    v[i] = std::strtod(p, &end);
    if (end == p || errno == ERANGE || !std::isfinite(v[i])) return false;
    p = end;
    while (*p == ' ' || *p == '\t') ++p;
    if (i < 4) {
      if (*p != ',') return false;
      ++p;
    }
  }
  while (*p == ' ' || *p == '\t' || *p == '\r') ++p;
  return *p == '\0';
}
}  // namespace

DemoDetections read_demo_detections(const std::string& path, const DemoVideo& video) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the detections file '" + path + "': " + std::strerror(errno));
  const std::size_t frames = video.frames.size();
  DemoDetections d;
  d.found.assign(frames, 0);
  d.box.assign(frames, {0, 0, 0, 0});
  std::vector<double> gap(frames, 1e9);  // how far from its frame's time the detection taken there is
  const double source_fps = video.source_fps > 0 ? video.source_fps : kModelFps;
  const double tolerance = std::min(0.5 / kModelFps, 0.5 / source_fps);
  double last_t = -1.0;
  std::string line;
  for (int n = 1; n <= kMaxDetectionLines && std::getline(in, line); ++n) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    double v[5];
    const auto fail = [&](const char* why) {
      throw std::runtime_error(path + ":" + std::to_string(n) + ": " + why + " (each line: time_s,x,y,w,h in the video's pixels)");
    };
    if (!parse_line(line, v)) fail("not five numbers separated by commas");
    if (v[0] < 0.0) fail("a negative time");
    if (v[0] <= last_t) fail("the time does not increase");
    if (!(v[3] > 0.0 && v[4] > 0.0)) fail("a box without width or height");
    last_t = v[0];
    ++d.lines;
    const long long k = std::llround(v[0] * kModelFps);
    if (k < 0 || k >= static_cast<long long>(frames)) continue;
    const std::size_t f = static_cast<std::size_t>(k);
    const double off = std::fabs(v[0] - static_cast<double>(k) / kModelFps);
    if (off > tolerance || off >= gap[f]) continue;
    // Into the models' picture, clipped to it; too small a remainder is no detection.
    double m[4];
    video.to_model_box(v + 1, m);
    const double x0 = std::clamp(m[0], 0.0, 640.0), y0 = std::clamp(m[1], 0.0, 480.0);
    const double x1 = std::clamp(m[0] + m[2], 0.0, 640.0), y1 = std::clamp(m[1] + m[3], 0.0, 480.0);
    if (x1 - x0 < kMinDemoBoxPx || y1 - y0 < kMinDemoBoxPx) continue;
    gap[f] = off;
    d.found[f] = 1;
    d.box[f] = {x0, y0, x1 - x0, y1 - y0};
  }
  if (in.bad()) throw std::runtime_error("cannot read the detections file '" + path + "': read error");
  for (std::uint8_t u : d.found) d.used += u;
  return d;
}

}  // namespace imitfilm::imitation
