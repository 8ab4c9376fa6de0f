// The style probability curve: one line per style over the snippet times, segment cuts as dashed
// grey lines. 900 x 400, legend to the right of the plot area.
#include "tools/report/flight_report.hpp"
#include "tools/report/plot_canvas.hpp"
#include "tools/report/style_palette.hpp"

#include <algorithm>
#include <cmath>

namespace imitfilm::report {

namespace {
constexpr int kWidthPx = 900;
constexpr int kHeightPx = 400;
const cv::Rect kArea{80, 40, 640, 290};
}  // namespace

bool plot_probabilities(const ProbabilityTrace& trace, const std::vector<BoundaryMark>& cuts,
                        const std::string& title, const std::string& png_path, std::string& error) {
  cv::Mat img(kHeightPx, kWidthPx, CV_8UC3, kWhite);
  const std::size_t n = std::min(trace.t_s.size(), trace.p.size());
  std::vector<double> t(trace.t_s.begin(), trace.t_s.begin() + static_cast<std::ptrdiff_t>(n));
  Range tr;
  const bool have_data = finite_range(t, tr);
  if (have_data) {
    for (const BoundaryMark& c : cuts) {
      if (!std::isfinite(c.t_s)) continue;
      tr.lo = std::min(tr.lo, c.t_s);
      tr.hi = std::max(tr.hi, c.t_s);
    }
    if (!(tr.hi - tr.lo > 1e-9)) tr = padded(tr, 0.0);
  }
  Axes ax(img, kArea, have_data ? tr : Range{0, 1}, Range{-0.02, 1.02});
  ax.draw_frame("time (s)", "probability", true);
  draw_title(img, title);
  if (!have_data) {
    ax.no_data();
    return write_png(img, png_path, error);
  }
  bool any_cut = false;
  for (const BoundaryMark& c : cuts) {
    ax.vline(c.t_s, kCutColor, 1, true);
    any_cut = any_cut || std::isfinite(c.t_s);
  }
  std::vector<LegendEntry> legend;
  std::vector<double> p(n);
  for (int s = 0; s < kStyles; ++s) {
    for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<double>(trace.p[i][static_cast<std::size_t>(s)]);
    ax.polyline(t, p, style_color(s), 2, false);
    legend.push_back({style_name(s), style_color(s), false, 2});
  }
  if (any_cut) legend.push_back({"segment cut", kCutColor, true, 1});
  draw_legend(img, {kArea.x + kArea.width + 30, kArea.y + 20}, legend);
  return write_png(img, png_path, error);
}

}  // namespace imitfilm::report
