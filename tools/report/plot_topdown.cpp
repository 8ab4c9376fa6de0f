// The top-down plot: drone and subject paths in world metres with equal axes (a metre is as long
// east as north), start (circle) and end (square) markers, arrows for the direction of travel and
// optional heading ticks of the drone. 800 x 800.
#include "tools/report/flight_report.hpp"
#include "tools/report/plot_canvas.hpp"
#include "tools/report/style_palette.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace imitfilm::report {

namespace {

constexpr int kSizePx = 800;
const cv::Rect kArea{90, 50, 640, 640};
constexpr int kTravelArrows = 8;   // direction-of-travel arrows per path
constexpr int kHeadingTicks = 24;  // heading ticks over the drone path
const cv::Scalar kHeadingColor{110, 50, 0};  // dark blue, apart from the drone path itself

bool first_finite(const PathXY& p, std::size_t n, bool from_end, std::size_t& idx) {
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = from_end ? n - 1 - k : k;
    if (std::isfinite(p.x_m[i]) && std::isfinite(p.y_m[i])) {
      idx = i;
      return true;
    }
  }
  return false;
}

void draw_path(Axes& ax, cv::Mat& img, const PathXY& p, const cv::Scalar& color) {
  const std::size_t n = std::min(p.x_m.size(), p.y_m.size());
  if (n == 0) return;
  ax.polyline(p.x_m, p.y_m, color, 2, false);
  // Travel arrows: from sample i to a sample a little further on, drawn in pixels.
  const std::size_t stride = std::max<std::size_t>(1, n / (kTravelArrows + 1));
  for (std::size_t i = stride; i + 1 < n; i += stride) {
    const std::size_t j = std::min(n - 1, i + std::max<std::size_t>(1, stride / 8));
    if (!std::isfinite(p.x_m[i]) || !std::isfinite(p.y_m[i]) || !std::isfinite(p.x_m[j]) ||
        !std::isfinite(p.y_m[j]))
      continue;
    const cv::Point2d a = ax.to_px(p.x_m[i], p.y_m[i]);
    const cv::Point2d b = ax.to_px(p.x_m[j], p.y_m[j]);
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (!(len > 0.5)) continue;
    const cv::Point2d dir = (b - a) * (1.0 / len);
    const cv::Point tail(static_cast<int>(std::lround(a.x)), static_cast<int>(std::lround(a.y)));
    const cv::Point head(static_cast<int>(std::lround(a.x + dir.x * 14)), static_cast<int>(std::lround(a.y + dir.y * 14)));
    if (ax.area().contains(tail) && ax.area().contains(head)) cv::arrowedLine(img, tail, head, color, 2, cv::LINE_AA, 0, 0.6);
  }
  std::size_t s = 0, e = 0;
  if (first_finite(p, n, false, s)) ax.marker_circle(p.x_m[s], p.y_m[s], 6, color);
  if (first_finite(p, n, true, e)) ax.marker_square(p.x_m[e], p.y_m[e], 5, color);
}

}  // namespace

bool plot_topdown(const PathXY& drone, const PathXY& subject, const std::vector<double>& drone_yaw_rad,
                  const std::string& title, const std::string& png_path, std::string& error) {
  cv::Mat img(kSizePx, kSizePx, CV_8UC3, kWhite);
  auto trimmed = [](const std::vector<double>& v, std::size_t n) {
    return std::vector<double>(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(std::min(n, v.size())));
  };
  const std::size_t nd = std::min(drone.x_m.size(), drone.y_m.size());
  const std::size_t ns = std::min(subject.x_m.size(), subject.y_m.size());
  std::vector<double> xs = trimmed(drone.x_m, nd), ys = trimmed(drone.y_m, nd);
  const std::vector<double> sx = trimmed(subject.x_m, ns), sy = trimmed(subject.y_m, ns);
  xs.insert(xs.end(), sx.begin(), sx.end());
  ys.insert(ys.end(), sy.begin(), sy.end());
  Range xr, yr;
  const bool have_data = finite_range(xs, xr) && finite_range(ys, yr);
  Range x{-10, 10}, y{-10, 10};
  if (have_data) {
    // Equal axes: one span for both, the larger one, at least 2 m, with a margin.
    const double span = std::max({xr.hi - xr.lo, yr.hi - yr.lo, 2.0}) * 1.1;
    const double cx = 0.5 * (xr.lo + xr.hi), cy = 0.5 * (yr.lo + yr.hi);
    x = {cx - span / 2, cx + span / 2};
    y = {cy - span / 2, cy + span / 2};
  }
  Axes ax(img, kArea, x, y);
  ax.draw_frame("east x (m)", "north y (m)", true);
  draw_title(img, title);
  if (!have_data) {
    ax.no_data();
    return write_png(img, png_path, error);
  }
  // Heading ticks first, so the paths are drawn over them.
  bool have_heading = false;
  if (drone_yaw_rad.size() == nd && nd > 0) {
    const double tick_m = (x.hi - x.lo) * 0.03;
    const std::size_t stride = std::max<std::size_t>(1, nd / kHeadingTicks);
    for (std::size_t i = 0; i < nd; i += stride) {
      const double yaw = drone_yaw_rad[i];
      if (!std::isfinite(yaw) || !std::isfinite(drone.x_m[i]) || !std::isfinite(drone.y_m[i])) continue;
      ax.line(drone.x_m[i], drone.y_m[i], drone.x_m[i] + tick_m * std::cos(yaw),
              drone.y_m[i] + tick_m * std::sin(yaw), kHeadingColor, 1, false);
      have_heading = true;
    }
  }
  draw_path(ax, img, subject, kSubjectColor);
  draw_path(ax, img, drone, kDroneColor);

  // Legend below the plot: the two paths, then what the markers mean.
  const int ly = kArea.y + kArea.height + 62;
  draw_legend(img, {kArea.x, ly}, {{"drone", kDroneColor, false, 2}, {"subject", kSubjectColor, false, 2}});
  int lx = kArea.x + 200;
  cv::circle(img, {lx, ly}, 6, kCutColor, cv::FILLED, cv::LINE_AA);
  draw_text(img, "start", {lx + 12, ly + 5}, kTextScale, kInkColor);
  lx += 90;
  cv::rectangle(img, cv::Rect(lx - 5, ly - 5, 11, 11), kCutColor, cv::FILLED);
  draw_text(img, "end", {lx + 12, ly + 5}, kTextScale, kInkColor);
  lx += 80;
  cv::arrowedLine(img, {lx - 7, ly}, {lx + 9, ly}, kCutColor, 2, cv::LINE_AA, 0, 0.6);
  draw_text(img, "direction of travel", {lx + 16, ly + 5}, kTextScale, kInkColor);
  if (have_heading) {
    cv::line(img, {kArea.x + 200 - 7, ly + 20}, {kArea.x + 200 + 9, ly + 20}, kHeadingColor, 1, cv::LINE_AA);
    draw_text(img, "drone heading (camera yaw)", {kArea.x + 212, ly + 25}, kTextScale, kInkColor);
  }
  return write_png(img, png_path, error);
}

}  // namespace imitfilm::report
