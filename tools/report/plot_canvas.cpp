#include "tools/report/plot_canvas.hpp"

#include "tools/report/style_palette.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace imitfilm::report {

namespace {

constexpr double kDashOnPx = 8.0;
constexpr double kDashOffPx = 5.0;
constexpr int kMaxTicks = 200;  // bound of the tick loop, far above any max_ticks asked for

// Pixel coordinates far outside the image are clamped before they become ints.
int to_int_px(double v) { return static_cast<int>(std::lround(std::clamp(v, -1.0e6, 1.0e6))); }
cv::Point ipt(cv::Point2d p) { return {to_int_px(p.x), to_int_px(p.y)}; }

// OpenCV spreads a 1 px antialiased line over two pale pixels; thin lines (grid, cuts, measured
// traces) stay crisp and in their true colour without it.
int line_type(int thickness) { return thickness <= 1 ? cv::LINE_8 : cv::LINE_AA; }

std::string tick_label(double v, double step) {
  int decimals = 0;
  if (step > 0 && step < 1) decimals = std::min(6, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  if (std::fabs(v) < step * 1e-6) v = 0.0;  // no "-0.0"
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

bool finite_range(const std::vector<double>& v, Range& out) {
  bool any = false;
  for (double d : v) {
    if (!std::isfinite(d)) continue;
    if (!any) {
      out.lo = out.hi = d;
      any = true;
    } else {
      out.lo = std::min(out.lo, d);
      out.hi = std::max(out.hi, d);
    }
  }
  return any;
}

Range padded(Range r, double pad_fraction) {
  double span = r.hi - r.lo;
  if (!(span > 1e-9)) {
    const double half = std::max(0.5, std::fabs(r.lo) * 0.05);
    r.lo -= half;
    r.hi += half;
    span = r.hi - r.lo;
  }
  r.lo -= span * pad_fraction;
  r.hi += span * pad_fraction;
  return r;
}

std::vector<double> nice_ticks(Range r, int max_ticks) {
  std::vector<double> ticks;
  const double span = r.hi - r.lo;
  if (!(span > 0) || !std::isfinite(span) || max_ticks < 1) return ticks;
  const double raw = span / max_ticks;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  const double step = (norm <= 1.0 ? 1.0 : norm <= 2.0 ? 2.0 : norm <= 5.0 ? 5.0 : 10.0) * mag;
  const double first = std::ceil(r.lo / step - 1e-9) * step;
  for (int i = 0; i < kMaxTicks; ++i) {
    const double v = first + i * step;
    if (v > r.hi + step * 1e-9) break;
    ticks.push_back(v);
  }
  return ticks;
}

void draw_text(cv::Mat& img, const std::string& text, cv::Point origin, double scale, const cv::Scalar& color,
               int thickness) {
  cv::putText(img, text, origin, kFont, scale, color, thickness, cv::LINE_AA);
}

int text_width_px(const std::string& text, double scale, int thickness) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, scale, thickness, &baseline).width;
}

void draw_vertical_text(cv::Mat& img, const std::string& text, cv::Point center, double scale,
                        const cv::Scalar& color) {
  int baseline = 0;
  const cv::Size sz = cv::getTextSize(text, kFont, scale, 1, &baseline);
  cv::Mat strip(sz.height + baseline + 4, sz.width + 4, img.type(), kWhite);
  cv::putText(strip, text, {2, sz.height + 2}, kFont, scale, color, 1, cv::LINE_AA);
  cv::Mat rotated;
  cv::rotate(strip, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
  cv::Rect dst(center.x - rotated.cols / 2, center.y - rotated.rows / 2, rotated.cols, rotated.rows);
  const cv::Rect inside = dst & cv::Rect(0, 0, img.cols, img.rows);
  if (inside.empty()) return;
  rotated(cv::Rect(inside.x - dst.x, inside.y - dst.y, inside.width, inside.height)).copyTo(img(inside));
}

void draw_title(cv::Mat& img, const std::string& title) {
  // A title wider than the image is cut with "..." rather than run off the edge.
  std::string t = title;
  const int max_px = img.cols - 8;
  for (std::size_t i = 0; i < title.size() && !t.empty() && text_width_px(t, kTitleScale, 1) > max_px; ++i) {
    t = title.substr(0, title.size() - i - 1) + "...";
  }
  const int w = text_width_px(t, kTitleScale, 1);
  draw_text(img, t, {std::max(4, (img.cols - w) / 2), 22}, kTitleScale, kInkColor, 1);
}

void draw_legend(cv::Mat& img, cv::Point top_left, const std::vector<LegendEntry>& entries) {
  int y = top_left.y;
  for (const LegendEntry& e : entries) {
    double phase = 0;
    draw_segment_px(img, {static_cast<double>(top_left.x), y + 0.0}, {top_left.x + 28.0, y + 0.0}, e.color,
                    e.thickness, e.dashed, phase);
    draw_text(img, e.label, {top_left.x + 34, y + 5}, kTextScale, kInkColor, 1);
    y += 20;
  }
}

void draw_segment_px(cv::Mat& img, cv::Point2d a, cv::Point2d b, const cv::Scalar& color, int thickness,
                     bool dashed, double& phase_px) {
  if (!dashed) {
    cv::line(img, ipt(a), ipt(b), color, thickness, line_type(thickness));
    return;
  }
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  const double period = kDashOnPx + kDashOffPx;
  if (!(len > 0)) return;
  // Walk the segment in pieces that end at dash boundaries; bounded by the segment length in periods.
  double s = 0;
  const int max_pieces = static_cast<int>(std::min(1.0e5, 2.0 * len / period + 4.0));
  for (int i = 0; i < max_pieces && s < len; ++i) {
    const double in_period = std::fmod(phase_px, period);
    const bool on = in_period < kDashOnPx;
    const double left = on ? kDashOnPx - in_period : period - in_period;
    const double step = std::min(left, len - s);
    if (on) {
      const cv::Point2d p0 = a + (b - a) * (s / len);
      const cv::Point2d p1 = a + (b - a) * ((s + step) / len);
      cv::line(img, ipt(p0), ipt(p1), color, thickness, line_type(thickness));
    }
    s += step;
    phase_px += step;
  }
}

Axes::Axes(cv::Mat& img, cv::Rect area, Range x, Range y) : img_(&img), area_(area), x_(x), y_(y) {}

cv::Point2d Axes::to_px(double x, double y) const {
  const double fx = (x - x_.lo) / (x_.hi - x_.lo);
  const double fy = (y - y_.lo) / (y_.hi - y_.lo);
  return {area_.x + fx * (area_.width - 1), area_.y + (1.0 - fy) * (area_.height - 1)};
}

void Axes::draw_frame(const std::string& x_title, const std::string& y_title, bool x_tick_labels) {
  cv::Mat& img = *img_;
  const int max_x_ticks = std::max(2, area_.width / 90);
  const int max_y_ticks = std::max(2, area_.height / 45);
  const std::vector<double> xt = nice_ticks(x_, max_x_ticks);
  const std::vector<double> yt = nice_ticks(y_, max_y_ticks);
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1.0;
  const double ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  const int bottom = area_.y + area_.height - 1;
  const int right = area_.x + area_.width - 1;
  for (double v : xt) {
    const int px = ipt(to_px(v, y_.lo)).x;
    cv::line(img, {px, area_.y}, {px, bottom}, kGridColor, 1);
    cv::line(img, {px, bottom}, {px, bottom + 5}, kInkColor, 1);
    if (x_tick_labels) {
      const std::string s = tick_label(v, xstep);
      draw_text(img, s, {px - text_width_px(s, kTextScale) / 2, bottom + 20}, kTextScale, kInkColor);
    }
  }
  for (double v : yt) {
    const int py = ipt(to_px(x_.lo, v)).y;
    cv::line(img, {area_.x, py}, {right, py}, kGridColor, 1);
    cv::line(img, {area_.x - 5, py}, {area_.x, py}, kInkColor, 1);
    const std::string s = tick_label(v, ystep);
    draw_text(img, s, {area_.x - 8 - text_width_px(s, kTextScale), py + 5}, kTextScale, kInkColor);
  }
  cv::rectangle(img, area_, kInkColor, 1);
  if (!x_title.empty()) {
    const int w = text_width_px(x_title, kTextScale);
    const int y = bottom + (x_tick_labels ? 40 : 18);
    draw_text(img, x_title, {area_.x + (area_.width - w) / 2, y}, kTextScale, kInkColor);
  }
  if (!y_title.empty()) {
    draw_vertical_text(img, y_title, {std::max(10, area_.x - 58), area_.y + area_.height / 2}, kTextScale,
                       kInkColor);
  }
}

bool Axes::clip(cv::Point2d& a, cv::Point2d& b) const {
  // Liang-Barsky on the area rectangle, in doubles (cv::clipLine works on ints).
  const double xmin = area_.x, xmax = area_.x + area_.width - 1;
  const double ymin = area_.y, ymax = area_.y + area_.height - 1;
  const double dx = b.x - a.x, dy = b.y - a.y;
  double t0 = 0, t1 = 1;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - xmin, xmax - a.x, a.y - ymin, ymax - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0) {
      t0 = std::max(t0, r);
    } else {
      t1 = std::min(t1, r);
    }
    if (t0 > t1) return false;
  }
  const cv::Point2d a0 = a;
  a = a0 + cv::Point2d(dx, dy) * t0;
  b = a0 + cv::Point2d(dx, dy) * t1;
  return true;
}

void Axes::polyline(const std::vector<double>& x, const std::vector<double>& y, const cv::Scalar& color,
                    int thickness, bool dashed) {
  const std::size_t n = std::min(x.size(), y.size());
  double phase = 0;
  bool have_prev = false;
  cv::Point2d prev;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      have_prev = false;
      continue;
    }
    const cv::Point2d p = to_px(x[i], y[i]);
    if (have_prev) {
      cv::Point2d a = prev, b = p;
      if (clip(a, b)) draw_segment_px(*img_, a, b, color, thickness, dashed, phase);
    } else if (i + 1 >= n || !std::isfinite(x[i + 1]) || !std::isfinite(y[i + 1])) {
      // An isolated sample would otherwise be invisible.
      if (area_.contains(ipt(p))) cv::circle(*img_, ipt(p), thickness + 1, color, cv::FILLED, cv::LINE_AA);
    }
    prev = p;
    have_prev = true;
  }
}

void Axes::line(double x0, double y0, double x1, double y1, const cv::Scalar& color, int thickness, bool dashed) {
  cv::Point2d a = to_px(x0, y0), b = to_px(x1, y1);
  double phase = 0;
  if (clip(a, b)) draw_segment_px(*img_, a, b, color, thickness, dashed, phase);
}

void Axes::vline(double x, const cv::Scalar& color, int thickness, bool dashed) {
  if (!std::isfinite(x) || x < x_.lo || x > x_.hi) return;
  line(x, y_.lo, x, y_.hi, color, thickness, dashed);
}

void Axes::marker_circle(double x, double y, int radius_px, const cv::Scalar& color) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  const cv::Point c = ipt(to_px(x, y));
  cv::circle(*img_, c, radius_px, color, cv::FILLED, cv::LINE_AA);
  cv::circle(*img_, c, radius_px, kInkColor, 1, cv::LINE_AA);
}

void Axes::marker_square(double x, double y, int half_px, const cv::Scalar& color) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  const cv::Point c = ipt(to_px(x, y));
  const cv::Rect r(c.x - half_px, c.y - half_px, 2 * half_px + 1, 2 * half_px + 1);
  cv::rectangle(*img_, r, color, cv::FILLED);
  cv::rectangle(*img_, r, kInkColor, 1);
}

void Axes::no_data() {
  const std::string s = "no data";
  const int w = text_width_px(s, 0.9, 2);
  draw_text(*img_, s, {area_.x + (area_.width - w) / 2, area_.y + area_.height / 2 + 10}, 0.9, kCutColor, 2);
}

bool write_png(const cv::Mat& img, const std::string& path, std::string& error) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, img, {cv::IMWRITE_PNG_COMPRESSION, 6});
  } catch (const cv::Exception& e) {
    error = "cannot write PNG " + path + ": " + e.what();
    return false;
  }
  if (!ok) {
    error = "cannot write PNG " + path + " (does the folder exist and is it writable? is the name *.png?)";
    return false;
  }
  return true;
}

}  // namespace imitfilm::report
