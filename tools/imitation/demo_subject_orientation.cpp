#include "tools/imitation/demo_subject_orientation.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/geometry/camera.hpp"

namespace imitfilm::imitation {

namespace {
// The direction of travel is the slope of a straight-line fit to the feet's track over this many
// frames either side (3 s at 4 fps), when the subject moves at least kMinSpeedHeights_s camera
// heights per second over it (0.04: 0.2 m/s under a camera 5 m up).
constexpr int kTravelWindowFrames = 6;
constexpr double kMinSpeedHeights_s = 0.04;
constexpr double kHorizonRz = -0.02;  // feet rays above this do not meet the ground in front
constexpr double kMaxFeetHeights = 40.0;  // feet further than this (in camera heights): unreliable
}  // namespace

SubjectOrientation estimate_subject_orientation(const std::vector<float>& fg, const DemoCameraMotion& camera,
                                                int frames, double fps) {
  SubjectOrientation out;
  const std::size_t nf = frames > 0 ? static_cast<std::size_t>(frames) : 0;
  out.orient.assign(nf * 2, 0.0f);
  for (std::size_t t = 0; t < nf; ++t) out.orient[t * 2 + 1] = 1.0f;  // facing, until known
  out.known.assign(nf, 0);
  if (nf == 0 || fg.size() < nf * 6 || camera.action.size() < nf * 7 || camera.pitch_rad.size() < nf ||
      camera.speed_over_height.size() < nf || !(fps > 0)) {
    return out;
  }
  static const double f_px = sim::PinholeCamera::zenmuse_x3_640x480().fx_px;
  const double dt = 1.0 / fps;
  // The camera's track and the feet in a world frame fixed to the first frame's heading, in camera
  // heights (z up, camera at height 1).
  std::vector<Eigen::Vector2d> cam(nf), feet(nf);
  std::vector<unsigned char> seen(nf, 0);
  double yaw = 0.0;
  Eigen::Vector2d c(0, 0);
  for (std::size_t t = 0; t < nf; ++t) {
    const float* a = camera.action.data() + t * 7;
    if (t > 0) {
      yaw += static_cast<double>(a[2]) * dt;
      const double soh = camera.speed_over_height[t];
      const Eigen::Vector2d v_h(a[3], a[4]);  // forward, left
      c += soh * dt * (Eigen::Rotation2Dd(yaw) * v_h);
    }
    cam[t] = c;
    const float* b = fg.data() + t * 6;
    if (!(b[2] > 0.0f && b[3] > 0.0f)) continue;
    const double x = (b[0] * 640.0 - 319.5) / f_px, y = ((b[1] + 0.5 * b[3]) * 480.0 - 239.5) / f_px;
    const Eigen::Vector3d r = heading_from_camera(camera.pitch_rad[t]) * Eigen::Vector3d(x, y, 1.0);  // the feet ray
    if (r.z() > kHorizonRz) continue;
    const Eigen::Vector3d g = r / -r.z();  // on the ground, camera heights
    if (g.head<2>().norm() > kMaxFeetHeights) continue;
    feet[t] = c + Eigen::Rotation2Dd(yaw) * g.head<2>();
    seen[t] = 1;
  }
  // Per frame: the travel direction (line fit over the window), then phi = travel - bearing(subject
  // to camera); held from the last known frame where the subject stands or is not seen.
  bool have = false;
  double last_phi = 0.0;
  for (std::size_t t = 0; t < nf; ++t) {
    const std::size_t lo = t > static_cast<std::size_t>(kTravelWindowFrames) ? t - kTravelWindowFrames : 0;
    const std::size_t hi = std::min(nf, t + kTravelWindowFrames + 1);
    double st = 0, stt = 0, n = 0;
    Eigen::Vector2d sp(0, 0), stp(0, 0);
    for (std::size_t k = lo; k < hi; ++k) {
      if (!seen[k]) continue;
      const double tk = static_cast<double>(k) * dt;
      st += tk;
      stt += tk * tk;
      sp += feet[k];
      stp += tk * feet[k];
      n += 1;
    }
    const double den = n * stt - st * st;
    if (seen[t] && n >= kTravelWindowFrames && den > 1e-9) {
      const Eigen::Vector2d vel = (n * stp - st * sp) / den;  // camera heights per second
      if (vel.norm() >= kMinSpeedHeights_s) {
        const Eigen::Vector2d to_cam = cam[t] - feet[t];
        last_phi = sim::wrap_angle(std::atan2(vel.y(), vel.x()) - std::atan2(to_cam.y(), to_cam.x()));
        have = true;
        out.known[t] = 1;
      }
    }
    if (have) {
      out.orient[t * 2] = static_cast<float>(std::sin(last_phi));
      out.orient[t * 2 + 1] = static_cast<float>(std::cos(last_phi));
    }
  }
  // Frames before the first known one take its value (the demo's start is framed like what follows).
  for (std::size_t t = 0; t < nf; ++t) {
    if (!out.known[t]) continue;
    for (std::size_t k = 0; k < t; ++k) {
      out.orient[k * 2] = out.orient[t * 2];
      out.orient[k * 2 + 1] = out.orient[t * 2 + 1];
    }
    break;
  }
  return out;
}

void apply_estimated_orientation(std::vector<float>& fg, const DemoCameraMotion& camera, int frames, double fps) {
  const SubjectOrientation o = estimate_subject_orientation(fg, camera, frames, fps);
  for (std::size_t t = 0; t < o.known.size() && t * 6 + 5 < fg.size(); ++t) {
    fg[t * 6 + 4] = o.orient[t * 2];
    fg[t * 6 + 5] = o.orient[t * 2 + 1];
  }
}

}  // namespace imitfilm::imitation
