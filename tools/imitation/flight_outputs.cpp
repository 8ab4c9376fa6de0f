#include "tools/imitation/flight_outputs.hpp"

#include <cstdio>
#include <stdexcept>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "tools/report/flight_report.hpp"
#include "tools/report/side_by_side.hpp"

namespace imitfilm::imitation {

namespace {
const char* style_text(int s) { return report::style_name(s); }
}  // namespace

WrittenFiles write_flight_outputs(const std::string& dir, const std::string& title, const DemoInput& demo,
                                  const FlightResult& flight, const CaptureVerdict& verdict,
                                  const std::vector<std::pair<std::string, std::string>>& facts,
                                  const std::string& log_path) {
  WrittenFiles out;
  std::string error;
  // The captured footage.
  const std::string captured = dir + "/captured.avi";
  {
    // FFmpeg's MJPG encoder: OpenCV 4.6's own one damages the last block of every frame
    // (tools/report/README.md).
    cv::VideoWriter w(captured, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 4.0, cv::Size(640, 480), true);
    if (!w.isOpened()) throw std::runtime_error("cannot write " + captured);
    cv::Mat bgr;
    for (const cv::Mat& f : flight.frames) {
      cv::cvtColor(f, bgr, cv::COLOR_GRAY2BGR);
      w.write(bgr);
    }
  }
  out.files.push_back({captured, "the footage the drone captured (4 fps)"});
  // Demo | captured.
  if (!demo.frames.empty()) {
    const std::string sbs = dir + "/side_by_side.avi";
    report::SideBySideWriter w;
    if (!w.open(sbs, 4.0, error)) throw std::runtime_error(error);
    const std::size_t n = std::max(demo.frames.size(), flight.frames.size());
    for (std::size_t i = 0; i < n; ++i) {
      const cv::Mat* d = i < demo.frames.size() ? &demo.frames[i] : nullptr;
      const cv::Mat* c = i < flight.frames.size() ? &flight.frames[i] : nullptr;
      std::string cap = "captured";
      if (i < flight.samples.size()) {
        const int seg = flight.samples[i].segment;
        if (seg < static_cast<int>(demo.style.file.n_segments)) {
          cap += std::string(", imitating ") + style_text(demo.style.file.segments[seg].style);
        }
      }
      if (!w.add(d, c, "demo: " + demo.description, cap, static_cast<double>(i) / 4.0, error)) {
        throw std::runtime_error(error);
      }
    }
    if (!w.close(error)) throw std::runtime_error(error);
    out.files.push_back({sbs, "demo and captured footage side by side"});
  }
  // The report.
  report::FlightReport rep;
  rep.title = title;
  rep.facts = facts;
  rep.demo.t_s = demo.style.curve_t_s;
  for (const auto& p : demo.style.curve) rep.demo.p.push_back(p);
  for (double t : demo.style.cut_t_s) rep.demo_cuts.push_back({t});
  // The flight's curve: the runtime's live self-check where it has one.
  for (const FlightSample& s : flight.samples) {
    if (!s.have_live_style) continue;
    rep.captured.t_s.push_back(s.t_s);
    rep.captured.p.push_back(s.live_probability);
  }
  double b = 0.0;
  for (std::size_t i = 0; i + 1 < demo.style.file.n_segments; ++i) {
    b += demo.style.file.segments[i].duration_s;
    rep.flight_cuts.push_back({b});
  }
  for (const SegmentVerdict& sv : verdict.segments) {
    report::SegmentRow row;
    row.demo_style = sv.demo_style;
    row.start_s = sv.start_s;
    row.duration_s = sv.duration_s;
    row.captured_style = sv.captured_style;
    row.agreement = sv.agreement;
    for (const std::string& m : sv.geometric_failed) row.geometric += (row.geometric.empty() ? "fail: " : ", ") + m;
    if (sv.geometric_pass) row.geometric = "pass";
    row.hidden_by_scene = sv.hidden_by_scene;
    row.lost_in_view = sv.lost_in_view;
    rep.segments.push_back(row);
  }
  for (const FlightSample& s : flight.samples) {
    rep.drone.x_m.push_back(s.camera.position_m.x());
    rep.drone.y_m.push_back(s.camera.position_m.y());
    rep.drone_yaw_rad.push_back(s.camera.yaw_rad);
    rep.subject.x_m.push_back(s.subject_m.x());
    rep.subject.y_m.push_back(s.subject_m.y());
  }
  for (std::size_t i = 0; i < flight.samples.size() && i < flight.truths.size(); ++i) {
    const FlightSample& s = flight.samples[i];
    const sim::FrameTruth& t = flight.truths[i];
    rep.actions.t_s.push_back(s.t_s);
    rep.actions.commanded.push_back(s.action);
    std::array<float, 7> m{};
    for (int k = 0; k < 3; ++k) {
      m[k] = static_cast<float>(t.action_w_rad_s[k]);
      m[3 + k] = static_cast<float>(t.action_v_dir[k]);
    }
    m[6] = static_cast<float>(t.action_s);
    rep.actions.measured.push_back(m);
  }
  for (const auto& f : out.files) rep.files.push_back({f.first.substr(dir.size() + 1), f.second});
  if (!log_path.empty()) rep.files.push_back({log_path.substr(log_path.rfind('/') + 1), "the flight log (imitfilm replay)"});
  if (!report::write_report(rep, dir, error)) throw std::runtime_error(error);
  out.files.push_back({dir + "/report.html", "the report: style curves, paths, actions, verdicts"});
  return out;
}

}  // namespace imitfilm::imitation
