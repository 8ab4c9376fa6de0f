#include "tools/imitation/demo_camera_motion.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "kernels/klt/motion_field.hpp"
#include "sim/geometry/camera.hpp"

namespace imitfilm::imitation {

namespace {

constexpr int kCells = klt::kGridCells;
// A frame's estimate pools the motion fields of the frames either side of it (the camera's motion
// changes little in 0.25 s): the simulator's scenes leave as few as 3 of the 64 cells with tracks
// in some frames. Measured on 50 rendered single-style demos (950 snippet ends): with one frame and
// 12 cells at least, the yaw rate's sign was right 503 of 536 times (|w.z| > 0.05) and v known 854
// of 950; pooling 3 frames and 8 cells, 536 of 536 and 950 of 950 (README).
constexpr int kPoolFrames = 1;           // frames either side
constexpr int kMaxPooledFrames = 2 * kPoolFrames + 1;
constexpr int kMinCells = 8;             // fewer cells with tracks over the pool: no estimate
constexpr int kMinGroundCells = 4;       // fewer cells on the ground: no speed over height
constexpr int kCoarseDirections = 1200;  // translation directions tried over the sphere
constexpr int kFineDirections = 400;     // then around the best one
constexpr double kFineRadiusRad = 0.12;  // about twice the coarse grid's spacing
// The camera translates (v is defined) when the flow that the translation explains is this many
// times the unexplained flow and at least kMinTranslationalFlow (normalised units per second:
// 0.01 is 0.9 px per frame at 4 fps).
constexpr double kTranslationOverResidual = 1.5;
constexpr double kMinTranslationalFlow = 0.01;
// The tilt window: frames either side, and how much evidence it needs (the smaller singular value
// of the scatter relative to the larger, and the larger's RMS in rad/s).
constexpr int kTiltWindowFrames = 12;
constexpr double kTiltMinTurnRad_s = 0.08;
constexpr double kTiltMaxSpread = 0.35;
// A camera that translates is taken to fly level, as the simulator's shots and most filming flights
// do: its direction of travel then lies on the horizon, which gives the tilt where it hardly turns.
// Weighted as a turn of this rate. Measured on 50 rendered single-style demos (950 snippet ends):
// tilt error median / 90th percentile 3.6 / 13.9 degrees with the turning alone, 0.8 / 3.5 with
// this cue at 0.3 (0.1: 0.8 / 4.8; 1: 1.1 / 6.6), v's angle error 6.1 / 15.1 -> 2.8 / 10.2 degrees
// (README; 0.9 / 3.6 and 2.7 / 10.3 with the committed fine search).
constexpr double kLevelWeightRad_s = 0.3;

struct Cell {
  double x, y;    // normalised image coordinates of the cell centre
  double fx, fy;  // normalised flow per second
};

// Rotational flow at (x, y) per unit W: rows of x' and y'.
inline Eigen::Vector3d rot_x(const Cell& c) { return {c.x * c.y, -(1.0 + c.x * c.x), c.y}; }
inline Eigen::Vector3d rot_y(const Cell& c) { return {1.0 + c.y * c.y, -c.x * c.y, -c.x}; }

struct Fit {
  double cost = 1e300;
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
};

// W for translation direction t: least squares of the flow across each cell's translational
// direction d = (-tx + x tz, -ty + y tz); a cell at the focus of expansion constrains both rows.
Fit fit_rotation(const Cell* cells, int n, const Eigen::Vector3d& t) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  double bb = 0.0;
  for (int i = 0; i < n; ++i) {
    const Cell& c = cells[i];
    const double dx = -t.x() + c.x * t.z(), dy = -t.y() + c.y * t.z();
    const double dn = std::sqrt(dx * dx + dy * dy);
    const auto add = [&](const Eigen::Vector3d& a, double b) {
      m += a * a.transpose();
      g += a * b;
      bb += b * b;
    };
    if (dn < 1e-9) {
      add(rot_x(c), c.fx);
      add(rot_y(c), c.fy);
    } else {
      const double nx = -dy / dn, ny = dx / dn;
      add(nx * rot_x(c) + ny * rot_y(c), nx * c.fx + ny * c.fy);
    }
  }
  Fit f;
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(m);
  if (ldlt.info() != Eigen::Success) return f;
  f.w = ldlt.solve(g);
  f.cost = std::max(0.0, bb - g.dot(f.w));
  return f;
}

// A Fibonacci sphere: n nearly even directions.
Eigen::Vector3d fibonacci(int k, int n) {
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  const double z = 1.0 - (2.0 * k + 1.0) / n;
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {r * std::cos(golden * k), r * std::sin(golden * k), z};
}

// The cells with tracks of up to kMaxPooledFrames motion fields, in normalised coordinates.
int gather_cells(const float* const* bg_frames, int count, Cell* cells) {
  static const double f_px = sim::PinholeCamera::zenmuse_x3_640x480().fx_px;
  constexpr double kW = 640.0, kH = 480.0;
  int n = 0;
  for (int fi = 0; fi < std::min(count, kMaxPooledFrames); ++fi) {
    const float* field = bg_frames[fi];
    for (int r = 0; r < klt::kGridRows; ++r) {
      for (int c = 0; c < klt::kGridCols; ++c) {
        const float vx = field[2 * (r * klt::kGridCols + c)], vy = field[2 * (r * klt::kGridCols + c) + 1];
        if (!std::isfinite(vx) || !std::isfinite(vy) || (vx == 0.0f && vy == 0.0f)) continue;
        const double u = (c + 0.5) * kW / klt::kGridCols - 0.5, v = (r + 0.5) * kH / klt::kGridRows - 0.5;
        cells[n++] = Cell{(u - 319.5) / f_px, (v - 239.5) / f_px, vx * kW / f_px, vy * kH / f_px};
      }
    }
  }
  return n;
}

// The frames pooled for frame t: t - kPoolFrames .. t + kPoolFrames within 1 .. nf - 1.
int pooled_frames(const std::vector<float>& bg, std::size_t nf, std::size_t t, const float** out) {
  int k = 0;
  for (long q = static_cast<long>(t) - kPoolFrames; q <= static_cast<long>(t) + kPoolFrames && k < kMaxPooledFrames; ++q) {
    if (q >= 1 && q < static_cast<long>(nf)) out[k++] = bg.data() + static_cast<std::size_t>(q) * 128;
  }
  return k;
}

// The camera's speed over its height above the ground (1/s) from the cells that look at the ground:
// a ground cell's derotated flow along its translational direction is |T| / Z, and its depth is
// Z = h / -r_z for the unnormalised ray r = (x, y, 1) in the heading frame. The median over the
// cells below the horizon; 0 where there are too few.
double speed_over_height(const Cell* cells, int n, const CameraFrameMotion& m, double pitch) {
  if (!m.ok || !m.translating) return 0.0;
  const Eigen::Vector3d w(m.w[0], m.w[1], m.w[2]);
  const Eigen::Vector3d up_in_camera = heading_from_camera(pitch).row(2);
  double ratio[kCells * kMaxPooledFrames];
  int k = 0;
  for (int i = 0; i < n; ++i) {
    const Cell& c = cells[i];
    const double rz = up_in_camera.dot(Eigen::Vector3d(c.x, c.y, 1.0));
    if (rz > -0.05) continue;  // at or above the horizon: not the ground
    const double dx = -m.t[0] + c.x * m.t[2], dy = -m.t[1] + c.y * m.t[2];
    const double d2 = dx * dx + dy * dy;
    if (d2 < 1e-6) continue;
    const double along = ((c.fx - rot_x(c).dot(w)) * dx + (c.fy - rot_y(c).dot(w)) * dy) / d2;  // |T| / Z
    if (along > 0) ratio[k++] = along / -rz;
  }
  if (k < kMinGroundCells) return 0.0;
  std::nth_element(ratio, ratio + k / 2, ratio + k);
  return ratio[k / 2];
}

}  // namespace

Eigen::Matrix3d heading_from_camera(double pitch_rad) {
  sim::CameraPose pose;
  pose.pitch_rad = pitch_rad;
  return pose.rotation_world_from_camera();  // yaw 0: the world frame is the heading frame
}

CameraFrameMotion solve_camera_frame_motion(const float* const* bg_frames, int count) {
  Cell cells[kCells * kMaxPooledFrames];
  const int n = gather_cells(bg_frames, count, cells);
  CameraFrameMotion out;
  if (n < kMinCells) return out;
  // Coarse, then fine: t and -t fit alike, so the upper half of the sphere (t.z >= 0) suffices.
  Eigen::Vector3d best_t(0, 0, 1);
  Fit best;
  for (int k = 0; k < kCoarseDirections; ++k) {
    Eigen::Vector3d t = fibonacci(k, kCoarseDirections);
    if (t.z() < 0) continue;
    const Fit f = fit_rotation(cells, n, t);
    if (f.cost < best.cost) best = f, best_t = t;
  }
  const Eigen::Vector3d centre = best_t;
  const Eigen::Vector3d a = std::abs(centre.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = centre.cross(a).normalized(), e2 = centre.cross(e1);
  for (int k = 0; k < kFineDirections; ++k) {
    // A disc of directions around the best (sunflower pattern), radius kFineRadiusRad.
    const double rr = kFineRadiusRad * std::sqrt((k + 0.5) / kFineDirections);
    const double ang = 3.14159265358979323846 * (3.0 - std::sqrt(5.0)) * k;
    const Eigen::Vector3d t = (centre + rr * (std::cos(ang) * e1 + std::sin(ang) * e2)).normalized();
    const Fit f = fit_rotation(cells, n, t);
    if (f.cost < best.cost) best = f, best_t = t;
  }
  // Depths positive: the derotated flow along d is rho |d|^2 with rho = 1 / Z > 0 (times |T|).
  double along = 0.0, trans_flow = 0.0;
  for (int i = 0; i < n; ++i) {
    const Cell& c = cells[i];
    const double dx = -best_t.x() + c.x * best_t.z(), dy = -best_t.y() + c.y * best_t.z();
    const double rx = c.fx - rot_x(c).dot(best.w), ry = c.fy - rot_y(c).dot(best.w);
    const double p = rx * dx + ry * dy;
    along += p;
    const double dn = std::sqrt(dx * dx + dy * dy);
    trans_flow += dn > 1e-9 ? std::abs(p) / dn : 0.0;
  }
  if (along < 0) best_t = -best_t;
  out.ok = true;
  out.residual = std::sqrt(best.cost / n);
  trans_flow /= n;
  out.translating = trans_flow > kMinTranslationalFlow && trans_flow > kTranslationOverResidual * out.residual;
  for (int k = 0; k < 3; ++k) {
    out.w[k] = best.w[k];
    out.t[k] = out.translating ? best_t[k] : 0.0;
  }
  return out;
}

DemoCameraMotion estimate_demo_camera_motion(const std::vector<float>& fg, const std::vector<float>& bg, int frames) {
  DemoCameraMotion d;
  const std::size_t nf = frames > 0 ? static_cast<std::size_t>(frames) : 0;
  d.action.assign(nf * 7, 0.0f);
  d.pitch_rad.assign(nf, static_cast<float>(kDefaultPitchRad));
  d.tilt_seen.assign(nf, 0);
  d.speed_over_height.assign(nf, 0.0f);
  if (nf == 0 || fg.size() < nf * 6 || bg.size() < nf * 128) return d;
  std::vector<CameraFrameMotion> m(nf);
  for (std::size_t t = 1; t < nf; ++t) {
    const float* fr[kMaxPooledFrames];
    m[t] = solve_camera_frame_motion(fr, pooled_frames(bg, nf, t, fr));
  }
  for (std::size_t t = 0; t < nf; ++t) {
    // The tilt: (sin p, cos p) is perpendicular to the yaw's (Wy, Wz) = (-cos p, sin p) * rate, and
    // for level flight to (tz, -ty) (the heading frame's vertical velocity, -ty cos p + tz sin p,
    // is zero), so it is the scatter's least direction over the window.
    const std::size_t lo = t > static_cast<std::size_t>(kTiltWindowFrames) ? t - kTiltWindowFrames : 0;
    const std::size_t hi = std::min(nf, t + kTiltWindowFrames + 1);
    Eigen::Matrix2d s = Eigen::Matrix2d::Zero();
    int used = 0;
    for (std::size_t k = lo; k < hi; ++k) {
      if (!m[k].ok) continue;
      const Eigen::Vector2d u(m[k].w[1], m[k].w[2]);
      s += u * u.transpose();
      if (m[k].translating) {
        const Eigen::Vector2d l(kLevelWeightRad_s * m[k].t[2], -kLevelWeightRad_s * m[k].t[1]);
        s += l * l.transpose();
      }
      ++used;
    }
    double pitch = kDefaultPitchRad;
    if (used > 0) {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(s / used);
      const double big = std::max(0.0, es.eigenvalues()[1]), small = std::max(0.0, es.eigenvalues()[0]);
      if (std::sqrt(big) > kTiltMinTurnRad_s && std::sqrt(small) < kTiltMaxSpread * std::sqrt(big)) {
        Eigen::Vector2d least = es.eigenvectors().col(0);  // (sin p, cos p) up to sign
        if (least.y() < 0) least = -least;
        pitch = std::clamp(std::atan2(least.x(), least.y()), -1.2, 0.6);
        d.tilt_seen[t] = 1;
      }
    }
    d.pitch_rad[t] = static_cast<float>(pitch);
    const CameraFrameMotion& c = m[t == 0 && nf > 1 ? 1 : t];
    float* a = d.action.data() + t * 7;
    if (c.ok) {
      const Eigen::Matrix3d r = heading_from_camera(pitch);
      const Eigen::Vector3d w = r * Eigen::Vector3d(c.w[0], c.w[1], c.w[2]);
      const Eigen::Vector3d v = r * Eigen::Vector3d(c.t[0], c.t[1], c.t[2]);
      a[0] = 0.0f;  // w.x is zero by the tilt's choice: a gimbal does not roll
      a[1] = static_cast<float>(w.y());
      a[2] = static_cast<float>(w.z());
      a[3] = static_cast<float>(v.x());
      a[4] = static_cast<float>(v.y());
      a[5] = static_cast<float>(v.z());
    }
    a[6] = fg[t * 6 + 3];
    if (c.ok && c.translating) {
      const float* fr[kMaxPooledFrames];
      Cell cells[kCells * kMaxPooledFrames];
      const int n = gather_cells(fr, pooled_frames(bg, nf, t == 0 && nf > 1 ? 1 : t, fr), cells);
      d.speed_over_height[t] = static_cast<float>(speed_over_height(cells, n, c, pitch));
    }
  }
  return d;
}

}  // namespace imitfilm::imitation
