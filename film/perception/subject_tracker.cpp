#include "film/perception/subject_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace imitfilm::film {

namespace {
// Median of the first n values (reorders them). Lower median for even n: deterministic and simple.
float median(float* v, int32_t n) {
  std::nth_element(v, v + (n - 1) / 2, v + n);
  return v[(n - 1) / 2];
}
}  // namespace

const char* to_string(TrackerState s) {
  switch (s) {
    case TrackerState::kNoBox: return "no box";
    case TrackerState::kTracking: return "tracking";
    case TrackerState::kLost: return "lost";
  }
  return "unknown";
}

bool SubjectTracker::configure(const SubjectTrackerConfig& c) {
  if (c.grid < 3 || c.grid > kMaxGrid || !(c.margin >= 0 && c.margin < 0.45f) || c.min_points < 3 ||
      c.min_points > c.grid * c.grid || !(c.max_scale_step > 1.0f) || !(c.min_box_px > 0) || !(c.background_tol >= 0) ||
      c.fine_levels < 0 || !(c.fine_max_motion_px >= 0)) {
    return false;
  }
  cfg_ = c;
  reset();
  return true;
}

void SubjectTracker::reset() {
  box_ = PixelBox{};
  state_ = TrackerState::kNoBox;
  reliable_ = 0;
  work_ = 0;
  last_start_ = PixelBox{};
  has_last_start_ = false;
}

bool SubjectTracker::set_box(const PixelBox& b, int32_t width, int32_t height) {
  const bool ok = std::isfinite(b.cx) && std::isfinite(b.cy) && std::isfinite(b.w) && std::isfinite(b.h) &&
                  b.w >= cfg_.min_box_px && b.h >= cfg_.min_box_px && b.cx - b.w / 2 >= 0 && b.cy - b.h / 2 >= 0 &&
                  b.cx + b.w / 2 <= static_cast<float>(width) && b.cy + b.h / 2 <= static_cast<float>(height);
  if (!ok) return false;
  if (state_ != TrackerState::kTracking) has_last_start_ = false;  // a new track: no last move
  box_ = b;
  state_ = TrackerState::kTracking;
  return true;
}

TrackerState SubjectTracker::step(const klt::Pyramid& prev, const klt::Pyramid& next, const klt::KltParams& params) {
  work_ = 0;
  if (state_ != TrackerState::kTracking) return state_;
  if (!cfg_.box_sized_windows || std::min(box_.w, box_.h) >= static_cast<float>(params.win)) {
    return track_once(prev, next, params, false);
  }
  // A pass with windows the size of the box; where it loses the subject, the box and the last move
  // are put back and the step is tracked again with the full window.
  const PixelBox box = box_, last_start = last_start_;
  const bool has_last_start = has_last_start_;
  if (track_once(prev, next, params, true) == TrackerState::kTracking) return state_;
  const std::uint32_t first_pass = work_;
  box_ = box;
  last_start_ = last_start;
  has_last_start_ = has_last_start;
  state_ = TrackerState::kTracking;
  track_once(prev, next, params, false);
  work_ += first_pass;
  return state_;
}

TrackerState SubjectTracker::track_once(const klt::Pyramid& prev, const klt::Pyramid& next, const klt::KltParams& params,
                                        bool box_sized) {
  work_ = 0;
  // Seed the grid inside the (margin-shrunk) box.
  const int32_t g = cfg_.grid;
  const float x0 = box_.cx - box_.w * (0.5f - cfg_.margin);
  const float y0 = box_.cy - box_.h * (0.5f - cfg_.margin);
  const float sx = box_.w * (1.0f - 2.0f * cfg_.margin) / static_cast<float>(g - 1);
  const float sy = box_.h * (1.0f - 2.0f * cfg_.margin) / static_cast<float>(g - 1);
  const int32_t n = g * g;
  for (int32_t j = 0; j < g; ++j) {
    for (int32_t i = 0; i < g; ++i) {
      p0_[j * g + i] = klt::Point2f{x0 + sx * static_cast<float>(i), y0 + sy * static_cast<float>(j)};
    }
  }
  // The ring (after the grid in the same arrays): two columns beside the box, at the subject's own
  // rows (the ground there is about as far away as the subject), more than half a KLT window out so
  // that their windows hold none of it. Points that fall outside the image simply fail to track.
  const int32_t ring = cfg_.reject_background ? kRingPoints : 0;
  const float gap = std::max(0.25f * box_.w, 0.5f * static_cast<float>(params.win) + 2.0f);
  for (int32_t j = 0; j < ring / 2; ++j) {
    const float y = box_.cy + box_.h * (0.8f * static_cast<float>(j) / static_cast<float>(ring / 2 - 1) - 0.4f);
    p0_[n + 2 * j] = klt::Point2f{box_.cx - box_.w / 2 - gap, y};
    p0_[n + 2 * j + 1] = klt::Point2f{box_.cx + box_.w / 2 + gap, y};
  }
  // The pyramid's coarse levels are what let a point follow a large move, and also what make a
  // small, flat subject's points follow the ground around it (above); the base level alone is used
  // while the box's last move (between the starts of the last two steps) was small.
  // A new track starts on the base level too: an operator's box is drawn round a subject the camera
  // holds in view (measured on 50 rendered demos: box on the subject in 3045 of 3545 frames, 2889
  // when the first step took the full pyramid).
  float last_move = 0.0f;
  if (has_last_start_) {
    const float mx = box_.cx - last_start_.cx, my = box_.cy - last_start_.cy;
    last_move = std::sqrt(mx * mx + my * my);
  }
  last_start_ = box_;
  has_last_start_ = true;
  klt::KltParams p = params;
  p.check_in_image = true;
  if (last_move <= cfg_.fine_max_motion_px) p.levels = std::min(cfg_.fine_levels, params.levels);
  if (box_sized) {
    const int32_t side = static_cast<int32_t>(std::min(box_.w, box_.h));  // the caller checked it is under params.win
    p.win = std::clamp(side | 1, kMinBoxWindow, params.win);
  }
  if (klt::track(prev, next, p0_.data(), n + ring, p, p1_.data(), s1_.data(), nullptr) != klt::Status::kOk ||
      klt::track(next, prev, p1_.data(), n + ring, p, pb_.data(), sb_.data(), nullptr) != klt::Status::kOk) {
    state_ = TrackerState::kLost;
    return state_;
  }
  work_ = static_cast<std::uint32_t>(2 * (n + ring));
  // Forward-backward errors of the points tracked both ways; keep those at or below the median.
  int32_t m = 0;
  for (int32_t k = 0; k < n; ++k) {
    if (s1_[k] != klt::PointStatus::kTracked || sb_[k] != klt::PointStatus::kTracked) continue;
    const float ex = pb_[k].x - p0_[k].x;
    const float ey = pb_[k].y - p0_[k].y;
    fb_[m] = std::sqrt(ex * ex + ey * ey);
    keep_[m] = k;
    ++m;
  }
  if (m < cfg_.min_points) {
    state_ = TrackerState::kLost;
    reliable_ = m;
    return state_;
  }
  std::array<float, kMaxTracked> tmp = fb_;
  const float fb_median = median(tmp.data(), m);
  int32_t r = 0;
  for (int32_t q = 0; q < m; ++q) {
    if (fb_[q] <= fb_median) keep_[r++] = keep_[q];
  }
  if (r < cfg_.min_points) {
    reliable_ = r;
    state_ = TrackerState::kLost;
    return state_;
  }
  // Drop the points that moved with the background beside the box, unless too few would remain.
  BackgroundFit bg;
  if (ring > 0 && fit_background(n, bg)) {
    const auto moved_with_background = [&](int32_t k) {
      const float u = (p0_[k].x - box_.cx) / box_.w, v = (p0_[k].y - box_.cy) / box_.h;
      const float bx = bg.x[0] + bg.x[1] * u + bg.x[2] * v, by = bg.y[0] + bg.y[1] * u + bg.y[2] * v;
      const float tol = std::max(1.0f, cfg_.background_tol * std::sqrt(bx * bx + by * by));
      const float ex = p1_[k].x - p0_[k].x - bx, ey = p1_[k].y - p0_[k].y - by;
      return ex * ex + ey * ey <= tol * tol;
    };
    int32_t own = 0;  // the points that moved otherwise, in keep_'s order
    for (int32_t q = 0; q < r; ++q) {
      if (!moved_with_background(keep_[q])) own_[own++] = keep_[q];
    }
    if (own >= cfg_.min_points) {
      std::copy(own_.begin(), own_.begin() + own, keep_.begin());
      r = own;
    }
  }
  reliable_ = r;
  for (int32_t q = 0; q < r; ++q) {
    dx_[q] = p1_[keep_[q]].x - p0_[keep_[q]].x;
    dy_[q] = p1_[keep_[q]].y - p0_[keep_[q]].y;
  }
  const float tx = median(dx_.data(), r);
  const float ty = median(dy_.data(), r);
  int32_t np = 0;
  for (int32_t a = 0; a < r; ++a) {
    for (int32_t b = a + 1; b < r; ++b) {
      const klt::Point2f u0 = p0_[keep_[a]], v0 = p0_[keep_[b]];
      const klt::Point2f u1 = p1_[keep_[a]], v1 = p1_[keep_[b]];
      const float d0 = std::sqrt((u0.x - v0.x) * (u0.x - v0.x) + (u0.y - v0.y) * (u0.y - v0.y));
      const float d1 = std::sqrt((u1.x - v1.x) * (u1.x - v1.x) + (u1.y - v1.y) * (u1.y - v1.y));
      if (d0 > 1.0f) ratios_[np++] = d1 / d0;
    }
  }
  const float scale = np > 0 ? median(ratios_.data(), np) : 1.0f;
  if (!(scale <= cfg_.max_scale_step && scale >= 1.0f / cfg_.max_scale_step)) {
    state_ = TrackerState::kLost;
    return state_;
  }
  PixelBox nb{box_.cx + tx, box_.cy + ty, box_.w * scale, box_.h * scale};
  // Clip to the image; a box that has mostly left it, or shrunk to nothing, is lost.
  const float W = static_cast<float>(next.width()), H = static_cast<float>(next.height());
  const float l = std::max(0.0f, nb.cx - nb.w / 2), t = std::max(0.0f, nb.cy - nb.h / 2);
  const float rr = std::min(W, nb.cx + nb.w / 2), bb = std::min(H, nb.cy + nb.h / 2);
  if (rr - l < cfg_.min_box_px || bb - t < cfg_.min_box_px || (rr - l) * (bb - t) < 0.3f * nb.w * nb.h) {
    state_ = TrackerState::kLost;
    return state_;
  }
  box_ = nb;
  return state_;
}

bool SubjectTracker::fit_background(int32_t n, BackgroundFit& fit) {
  // The ring's points tracked both ways, those with at most their median forward-backward error.
  std::array<float, kRingPoints> fb{};
  std::array<int32_t, kRingPoints> idx{};
  int32_t m = 0;
  for (int32_t k = n; k < n + kRingPoints; ++k) {
    if (s1_[k] != klt::PointStatus::kTracked || sb_[k] != klt::PointStatus::kTracked) continue;
    const float ex = pb_[k].x - p0_[k].x, ey = pb_[k].y - p0_[k].y;
    fb[m] = std::sqrt(ex * ex + ey * ey);
    idx[m] = k;
    ++m;
  }
  if (m < kRingPoints / 4) return false;
  std::array<float, kRingPoints> tmp = fb;
  const float fb_median = median(tmp.data(), m);
  // Least squares d = c0 + c1 u + c2 v in the box's own coordinates (u, v: offsets from its centre
  // over its width and height), so that the ground's expansion or rotation around a subject the
  // camera moves towards or circles is modelled, not only its shift. Normal equations by Cramer's rule.
  double a[3][3] = {}, rx[3] = {}, ry[3] = {};
  int32_t used = 0;
  for (int32_t q = 0; q < m; ++q) {
    if (fb[q] > fb_median) continue;
    const int32_t k = idx[q];
    const double f[3] = {1.0, (p0_[k].x - box_.cx) / box_.w, (p0_[k].y - box_.cy) / box_.h};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) a[r][c] += f[r] * f[c];
      rx[r] += f[r] * static_cast<double>(p1_[k].x - p0_[k].x);
      ry[r] += f[r] * static_cast<double>(p1_[k].y - p0_[k].y);
    }
    ++used;
  }
  const auto det3 = [](const double m3[3][3]) {
    return m3[0][0] * (m3[1][1] * m3[2][2] - m3[1][2] * m3[2][1]) - m3[0][1] * (m3[1][0] * m3[2][2] - m3[1][2] * m3[2][0]) +
           m3[0][2] * (m3[1][0] * m3[2][1] - m3[1][1] * m3[2][0]);
  };
  const double d = det3(a);
  // Both columns and at least two rows needed; otherwise (or with too few points) the mean shift only.
  if (used < 4 || !(std::abs(d) > 1e-3 * static_cast<double>(used) * used * used)) {
    if (used == 0) return false;
    fit = BackgroundFit{{static_cast<float>(rx[0] / used), 0, 0}, {static_cast<float>(ry[0] / used), 0, 0}};
    return true;
  }
  for (int c = 0; c < 3; ++c) {
    double bxm[3][3], bym[3][3];
    for (int r = 0; r < 3; ++r) {
      for (int cc = 0; cc < 3; ++cc) {
        bxm[r][cc] = cc == c ? rx[r] : a[r][cc];
        bym[r][cc] = cc == c ? ry[r] : a[r][cc];
      }
    }
    fit.x[c] = static_cast<float>(det3(bxm) / d);
    fit.y[c] = static_cast<float>(det3(bym) / d);
  }
  return true;
}

}  // namespace imitfilm::film
