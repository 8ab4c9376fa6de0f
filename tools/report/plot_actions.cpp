// The action traces: three stacked panels sharing the time axis: w (rad/s, 3 lines), v (unit
// direction, 3 lines), s (subject on-screen height / image height); commanded solid, measured
// dashed and thinner. 900 x 720, legends to the right of each panel.
#include "tools/report/flight_report.hpp"
#include "tools/report/plot_canvas.hpp"
#include "tools/report/style_palette.hpp"

#include <algorithm>
#include <cmath>

namespace imitfilm::report {

namespace {

constexpr int kWidthPx = 900;
constexpr int kHeightPx = 720;
constexpr int kPanelX = 80, kPanelW = 660, kPanelH = 190;
constexpr int kPanelY[3] = {40, 260, 480};

struct Panel {
  int first;  // first component of the action vector
  int count;
  const char* y_title;
  const char* names[3];
};
constexpr Panel kPanels[3] = {
    {0, 3, "w (rad/s)", {"wx", "wy", "wz"}},
    {3, 3, "v (unit vector)", {"vx", "vy", "vz"}},
    {6, 1, "s (box h / image h)", {"s", "", ""}},
};

std::vector<double> component(const std::vector<std::array<float, 7>>& rows, std::size_t n, int c) {
  std::vector<double> v(std::min(n, rows.size()));
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<double>(rows[i][static_cast<std::size_t>(c)]);
  return v;
}

}  // namespace

bool plot_actions(const ActionTrace& trace, const std::string& title, const std::string& png_path,
                  std::string& error) {
  cv::Mat img(kHeightPx, kWidthPx, CV_8UC3, kWhite);
  draw_title(img, title);
  const std::size_t n = trace.t_s.size();
  const std::vector<double> t = trace.t_s;
  Range tr{0, 1};
  const bool have_time = finite_range(t, tr) && (!trace.commanded.empty() || !trace.measured.empty());
  if (have_time && !(tr.hi - tr.lo > 1e-9)) tr = padded(tr, 0.0);

  for (int k = 0; k < 3; ++k) {
    const Panel& pn = kPanels[k];
    const cv::Rect area(kPanelX, kPanelY[k], kPanelW, kPanelH);
    std::vector<std::vector<double>> cmd, meas;
    std::vector<double> all;
    for (int c = 0; c < pn.count; ++c) {
      cmd.push_back(component(trace.commanded, n, pn.first + c));
      meas.push_back(component(trace.measured, n, pn.first + c));
      all.insert(all.end(), cmd.back().begin(), cmd.back().end());
      all.insert(all.end(), meas.back().begin(), meas.back().end());
    }
    Range yr;
    const bool have = have_time && finite_range(all, yr);
    if (!have) {
      yr = {-1, 1};
    } else if (k == 1) {
      yr = {std::min(-1.05, yr.lo), std::max(1.05, yr.hi)};  // a unit vector: show the whole [-1, 1]
    } else if (k == 2 && yr.lo >= 0) {
      yr = {0, std::max(0.1, yr.hi * 1.1)};
    } else {
      yr = padded(yr, 0.08);
    }
    Axes ax(img, area, tr, yr);
    const bool last = k == 2;
    ax.draw_frame(last ? "time (s)" : "", pn.y_title, last);
    if (!have) {
      ax.no_data();
      continue;
    }
    std::vector<LegendEntry> legend;
    for (int c = 0; c < pn.count; ++c) {
      const cv::Scalar color = pn.count == 1 ? axis_color(3) : axis_color(c);
      ax.polyline(t, meas[static_cast<std::size_t>(c)], color, 1, true);
      ax.polyline(t, cmd[static_cast<std::size_t>(c)], color, 2, false);
      legend.push_back({pn.names[c], color, false, 2});
    }
    legend.push_back({"commanded", kInkColor, false, 2});
    legend.push_back({"measured", kInkColor, true, 1});
    draw_legend(img, {kPanelX + kPanelW + 24, kPanelY[k] + 15}, legend);
  }
  return write_png(img, png_path, error);
}

}  // namespace imitfilm::report
