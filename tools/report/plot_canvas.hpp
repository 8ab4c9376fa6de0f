// The drawing kit every plot of the report shares: a data-to-pixel mapping for one panel (Axes) with
// a grid, ticks with labels and axis titles, polylines that skip non-finite samples, dashed lines,
// markers, a legend, a title and PNG output. Internal to tools/report.
#pragma once

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace imitfilm::report {

struct Range {
  double lo = 0;
  double hi = 1;
};

// Range of the finite values of v; false if there is none.
bool finite_range(const std::vector<double>& v, Range& out);
// Widens a range of zero (or tiny) span and adds `pad_fraction` of the span on both sides.
Range padded(Range r, double pad_fraction);
// Ticks on 1, 2, 5 x 10^k steps, at most about max_ticks of them, all inside r.
std::vector<double> nice_ticks(Range r, int max_ticks);

struct LegendEntry {
  std::string label;
  cv::Scalar color;
  bool dashed = false;
  int thickness = 2;
};

inline constexpr int kFont = 0;  // cv::FONT_HERSHEY_SIMPLEX
inline constexpr double kTextScale = 0.45;
inline constexpr double kTitleScale = 0.6;

void draw_text(cv::Mat& img, const std::string& text, cv::Point origin, double scale, const cv::Scalar& color,
               int thickness = 1);
int text_width_px(const std::string& text, double scale, int thickness = 1);
// Text rotated by 90 degrees (reading bottom to top), centred on `center`.
void draw_vertical_text(cv::Mat& img, const std::string& text, cv::Point center, double scale,
                        const cv::Scalar& color);
// The plot title, centred in the top 30 px.
void draw_title(cv::Mat& img, const std::string& title);
// One entry a line, a short line sample then the label, from top_left down.
void draw_legend(cv::Mat& img, cv::Point top_left, const std::vector<LegendEntry>& entries);
// A dashed (8 px on, 5 px off) or solid segment in pixels; `phase_px` carries the dash pattern across
// the segments of one polyline.
void draw_segment_px(cv::Mat& img, cv::Point2d a, cv::Point2d b, const cv::Scalar& color, int thickness,
                     bool dashed, double& phase_px);

// One panel: `area` (pixels of img) shows the data ranges x and y.
class Axes {
 public:
  Axes(cv::Mat& img, cv::Rect area, Range x, Range y);

  // Grid lines at the ticks, the frame, tick labels and the two axis titles (with units).
  void draw_frame(const std::string& x_title, const std::string& y_title, bool x_tick_labels = true);
  cv::Point2d to_px(double x, double y) const;
  // The finite runs of (x[i], y[i]); a NaN or infinite sample breaks the line. Clipped to the area.
  void polyline(const std::vector<double>& x, const std::vector<double>& y, const cv::Scalar& color,
                int thickness, bool dashed);
  void line(double x0, double y0, double x1, double y1, const cv::Scalar& color, int thickness, bool dashed);
  // A vertical line over the whole height at data x (nothing if x is outside the range).
  void vline(double x, const cv::Scalar& color, int thickness, bool dashed);
  void marker_circle(double x, double y, int radius_px, const cv::Scalar& color);
  void marker_square(double x, double y, int half_px, const cv::Scalar& color);
  // "no data" in the middle of the area.
  void no_data();
  cv::Rect area() const { return area_; }

 private:
  bool clip(cv::Point2d& a, cv::Point2d& b) const;

  cv::Mat* img_;
  cv::Rect area_;
  Range x_, y_;
};

// cv::imwrite as PNG; false + an error naming the path when it cannot be written.
bool write_png(const cv::Mat& img, const std::string& path, std::string& error);

}  // namespace imitfilm::report
