#include "sim/closed_loop/sim_detector.hpp"

#include <algorithm>

namespace imitfilm::sim {

SimDetector::SimDetector(const DetectorConfig& config) : config_(config), rng_(config.seed) {
  const PinholeCamera cam = PinholeCamera::zenmuse_x3_640x480();
  width_px_ = cam.width_px;
  height_px_ = cam.height_px;
}

Detection SimDetector::detect(const FrameTruth& truth) {
  // Fixed draw order: miss, centre x, centre y, width, height.
  const bool missed = rng_.chance(config_.miss_probability);
  const double nx = rng_.normal(), ny = rng_.normal(), nw = rng_.normal(), nh = rng_.normal();
  Detection d;
  if (!truth.visible || missed) return d;
  const double h = truth.box_h, w = truth.box_w;
  const double cx = truth.box_x + 0.5 * w + config_.centre_sigma_frac * h * nx;
  const double cy = truth.box_y + 0.5 * h + config_.centre_sigma_frac * h * ny;
  const double ww = std::max(0.0, w * (1.0 + config_.size_sigma_frac * nw));
  const double hh = std::max(0.0, h * (1.0 + config_.size_sigma_frac * nh));
  const double x0 = std::clamp(cx - 0.5 * ww, 0.0, static_cast<double>(width_px_));
  const double x1 = std::clamp(cx + 0.5 * ww, 0.0, static_cast<double>(width_px_));
  const double y0 = std::clamp(cy - 0.5 * hh, 0.0, static_cast<double>(height_px_));
  const double y1 = std::clamp(cy + 0.5 * hh, 0.0, static_cast<double>(height_px_));
  if (!(x1 > x0 && y1 > y0)) return d;
  d.found = true;
  d.cx_px = 0.5 * (x0 + x1);
  d.cy_px = 0.5 * (y0 + y1);
  d.w_px = x1 - x0;
  d.h_px = y1 - y0;
  return d;
}

}  // namespace imitfilm::sim
