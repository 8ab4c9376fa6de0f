// The flight report: the plots of one imitation flight (style probabilities of demo and capture,
// the top-down paths of drone and subject, the action traces) as PNG files drawn with OpenCV, and
// one self-contained HTML page that shows them beside the facts, the segments and the files of
// the flight. Host only. Requirements REP-001.. are in README.md.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace imitfilm::report {

inline constexpr int kStyles = 5;  // order: fly-by, fly-through, follow, orbiting, super-dolly

// "fly-by", "fly-through", "follow", "orbiting", "super-dolly"; "?" outside 0..4.
const char* style_name(int i);

// One row per snippet: its time and the five style probabilities.
struct ProbabilityTrace {
  std::vector<double> t_s;
  std::vector<std::array<float, kStyles>> p;
};

struct SegmentRow {
  int demo_style = 0;
  double start_s = 0, duration_s = 0;
  int captured_style = -1;
  double agreement = 0;  // fraction of the segment's snippets classified as demo_style
  // Beside the verdict, for a reader of a failed flight (tools/imitation capture_eval): the
  // geometric judge ("pass", or the measures that failed), and the shares of the segment's frames
  // in which the scene hid the subject and in which it was in view but lost by the tracker.
  std::string geometric;
  double hidden_by_scene = 0, lost_in_view = 0;
};

struct PathXY {
  std::vector<double> x_m, y_m;  // world ENU metres, x east, y north
};

// w(3) rad/s, v(3) unit direction, s (subject on-screen height / image height).
struct ActionTrace {
  std::vector<double> t_s;
  std::vector<std::array<float, 7>> commanded, measured;
};

struct BoundaryMark {
  double t_s;  // segment boundaries, drawn as vertical lines
};

struct FlightReport {
  std::string title;  // e.g. "imitfilm demo: orbiting, scene seed 7"
  std::vector<std::pair<std::string, std::string>> facts;  // key/value table at the top
  ProbabilityTrace demo, captured;
  std::vector<BoundaryMark> demo_cuts, flight_cuts;
  std::vector<SegmentRow> segments;
  PathXY drone, subject;              // the top-down plot
  std::vector<double> drone_yaw_rad;  // optional, same length as drone: heading ticks (ENU, 0 = east, CCW)
  ActionTrace actions;
  std::vector<std::pair<std::string, std::string>> files;  // (file name in dir, what it is)
};

// Each plot is one PNG. Empty input is not an error: the plot says "no data". false + error (which
// names the path) when the PNG cannot be written.
// 900 x 400: time on x, probability 0..1 on y, one colour per style, cuts as dashed grey lines.
bool plot_probabilities(const ProbabilityTrace& trace, const std::vector<BoundaryMark>& cuts,
                        const std::string& title, const std::string& png_path, std::string& error);
// 800 x 800, equal axes: both paths, start (circle) and end (square) markers, heading ticks.
bool plot_topdown(const PathXY& drone, const PathXY& subject, const std::vector<double>& drone_yaw_rad,
                  const std::string& title, const std::string& png_path, std::string& error);
// 900 x 720: 3 stacked panels w (3 lines), v (3), s; commanded solid, measured dashed and thinner.
bool plot_actions(const ActionTrace& trace, const std::string& title, const std::string& png_path,
                  std::string& error);

// Writes dir/report.html (self-contained: inline CSS, no scripts) and the PNGs it shows:
// probabilities_demo.png, probabilities_flight.png, topdown.png, actions.png; creates dir if needed.
// Every string is HTML-escaped. A file of `files` that exists in dir is a link, one that does not is
// marked "missing".
bool write_report(const FlightReport& report, const std::string& dir, std::string& error);

}  // namespace imitfilm::report
