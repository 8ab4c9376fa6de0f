#include "tools/imitation/capture_eval.hpp"

#include <algorithm>
#include <stdexcept>

#include "models/features/extract.hpp"
#include "sim/geometry/camera.hpp"
#include "sim/groundtruth/frame_truth.hpp"

namespace imitfilm::imitation {

sim::StyleCheckThresholds flown_thresholds() {
  sim::StyleCheckThresholds t;
  t.orbit_distance_tolerance = 0.25;
  t.orbit_min_sweep_rad = sim::kPi / 3;
  t.framed_fraction = 0.8;
  t.follow_distance_tolerance = 0.25;
  t.follow_max_heading_error_rad = 45.0 * sim::kPi / 180.0;
  t.flyby_max_lateral_fraction = 0.10;
  t.flyby_min_yaw_sweep_rad = 45.0 * sim::kPi / 180.0;
  t.flythrough_max_yaw_range_rad = 10.0 * sim::kPi / 180.0;
  t.flythrough_max_pass_distance_m = 3.0;
  t.flythrough_min_clearance_m = 1.5;
  t.dolly_backward_fraction = 0.8;
  t.dolly_facing_fraction = 0.8;
  return t;
}

CaptureVerdict judge_capture(const FlightResult& flight, const film::StyleFile& demo,
                             const sim::StyleCheckThresholds& thresholds, const std::vector<int>* label_styles) {
  CaptureVerdict v;
  const std::size_t n = std::min(flight.truths.size(), flight.samples.size());
  if (flight.frames.size() < n) throw std::runtime_error("the flight kept no frames to judge (keep_frames)");
  double seg_start = 0.0;
  bool all_class = demo.n_segments > 0, all_geo = demo.n_segments > 0;
  for (std::size_t s = 0; s < demo.n_segments; ++s) {
    SegmentVerdict sv;
    sv.demo_style = demo.segments[s].style;
    sv.start_s = seg_start;
    sv.duration_s = demo.segments[s].duration_s;
    seg_start += sv.duration_s;
    // This segment's frames, after the spin-up.
    std::vector<std::size_t> idx;
    int live_agree = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const FlightSample& fs = flight.samples[i];
      if (fs.segment != static_cast<int>(s) || fs.mission_done || fs.t_s < kSpinUpS) continue;
      if (fs.t_s >= sv.start_s + sv.duration_s + 0.01) continue;
      idx.push_back(i);
      if (fs.have_live_style) {
        ++sv.live_snippets;
        int best = 0;
        for (int c = 1; c < 5; ++c) best = fs.live_probability[c] > fs.live_probability[best] ? c : best;
        live_agree += best == sv.demo_style ? 1 : 0;
      }
    }
    sv.frames = static_cast<int>(idx.size());
    int hidden = 0, lost = 0;
    for (std::size_t i : idx) {
      hidden += sim::hidden_by_scene(flight.truths[i]) ? 1 : 0;
      lost += flight.truths[i].visible && !flight.samples[i].subject_visible ? 1 : 0;
    }
    const double frames_judged = static_cast<double>(std::max<std::size_t>(idx.size(), 1));
    sv.hidden_by_scene = static_cast<double>(hidden) / frames_judged;
    sv.lost_in_view = static_cast<double>(lost) / frames_judged;
    sv.live_agreement = sv.live_snippets > 0 ? static_cast<double>(live_agree) / sv.live_snippets : 0.0;
    if (idx.size() >= 8) {
      std::vector<sim::FrameTruth> truths;
      for (std::size_t i : idx) truths.push_back(flight.truths[i]);
      const models::features::ClipFeatures f = models::features::extract_frames(
          truths, 4.0, [&](int k, cv::Mat& out) { out = flight.frames[idx[static_cast<std::size_t>(k)]]; },
          "segment " + std::to_string(s));
      const StyleExtraction e = classify_features(f.fg, f.bg, f.frames, 4.0, false);
      const film::StyleSegment& seg = e.file.segments[0];
      sv.captured_style = seg.style;
      sv.captured_probability = seg.probability[seg.style];
      int agree = 0;
      for (const auto& p : e.curve) {
        int best = 0;
        for (int c = 1; c < 5; ++c) best = p[c] > p[best] ? c : best;
        agree += best == sv.demo_style ? 1 : 0;
      }
      sv.agreement = e.curve.empty() ? 0.0 : static_cast<double>(agree) / static_cast<double>(e.curve.size());
      const int judged = label_styles != nullptr && s < label_styles->size() ? (*label_styles)[s] : sv.demo_style;
      const sim::StyleCheck check =
          sim::check_style(truths, static_cast<sim::Style>(judged), sim::PinholeCamera::zenmuse_x3_640x480(), thresholds);
      sv.geometric_pass = check.pass;
      sv.geometric_summary = check.summary();
      for (const sim::StyleMeasure& m : check.measures) {
        if (!m.pass) sv.geometric_failed.push_back(m.name);
      }
    } else {
      sv.geometric_summary = "too few frames to judge";
    }
    all_class = all_class && sv.captured_style == sv.demo_style;
    all_geo = all_geo && sv.geometric_pass;
    v.segments.push_back(sv);
  }
  // The whole flight with the cut rule (mixed demos: are the boundaries where the demo's were?).
  std::vector<sim::FrameTruth> truths;
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < n; ++i) {
    if (flight.samples[i].mission_done) continue;
    idx.push_back(i);
    truths.push_back(flight.truths[i]);
  }
  if (idx.size() >= 8) {
    const models::features::ClipFeatures f = models::features::extract_frames(
        truths, 4.0, [&](int k, cv::Mat& out) { out = flight.frames[idx[static_cast<std::size_t>(k)]]; }, "flight");
    v.whole = classify_features(f.fg, f.bg, f.frames, 4.0, true);
  }
  v.classified_ok = all_class;
  v.geometric_ok = all_geo;
  return v;
}

}  // namespace imitfilm::imitation
