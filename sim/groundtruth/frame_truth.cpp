#include "sim/groundtruth/frame_truth.hpp"

#include <algorithm>
#include <cmath>

#include "sim/groundtruth/action.hpp"
#include "sim/render/box_raster.hpp"
#include "sim/render/polygon_clip.hpp"

namespace imitfilm::sim {

namespace {

// Ray (origin o, direction d, 0 < t < 1) against an upright box turned by yaw (slab test in its frame).
bool ray_hits_box(const Vec3& o, const Vec3& d, const Box& b) {
  const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
  const Vec3 lo(c * (o.x() - b.centre_m.x()) + s * (o.y() - b.centre_m.y()),
                -s * (o.x() - b.centre_m.x()) + c * (o.y() - b.centre_m.y()), o.z());
  const Vec3 ld(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z());
  const double mins[3] = {-b.half_length_m, -b.half_width_m, b.z_min_m};
  const double maxs[3] = {b.half_length_m, b.half_width_m, b.z_max_m};
  double t0 = 0.0, t1 = 1.0;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(ld[i]) < 1e-12) {
      if (lo[i] < mins[i] || lo[i] > maxs[i]) return false;
      continue;
    }
    double ta = (mins[i] - lo[i]) / ld[i], tb = (maxs[i] - lo[i]) / ld[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

FrameTruth frame_truth(const ClipWorld& w, int index, double t_s) {
  const Trajectory& traj = *w.trajectory;
  return frame_truth_at(*w.scene, *w.subject, *w.look, *w.camera, [&](double t) { return traj.at(t); }, index, t_s,
                        traj.style_at(t_s), traj.segment_at(t_s));
}

FrameTruth frame_truth_at(const Scene& scene, const SubjectTrack& subject, const PersonLook& look,
                          const PinholeCamera& camera, const std::function<CameraPose(double)>& pose_at, int index,
                          double t_s, Style style, int segment) {
  FrameTruth f;
  f.index = index;
  f.t_s = t_s;
  f.camera = pose_at(t_s);
  f.segment = segment;
  f.style = style;
  const CameraMotion m = camera_motion(pose_at, t_s);
  f.camera_velocity_m_s = m.velocity_world_m_s;
  f.action_w_rad_s = m.angular_velocity_h_rad_s;
  f.action_v_dir = m.velocity_dir_h;

  const SubjectState st = subject.at(t_s);
  f.subject_position_m = st.position_m;
  f.subject_velocity_m_s = st.velocity_m_s;
  f.subject_yaw_rad = wrap_angle(st.yaw_rad);
  f.subject_smoothed_yaw_rad = wrap_angle(st.smoothed_yaw_rad);
  f.subject_height_m = subject.config().height_m;

  const Vec3 to_cam = f.camera.position_m - st.position_m;
  const double phi = wrap_angle(st.yaw_rad - std::atan2(to_cam.y(), to_cam.x()));
  f.orient_sin = std::sin(phi);
  f.orient_cos = std::cos(phi);

  // Box: the projected extent of every body part.
  std::vector<Box> parts;
  person_boxes(st, f.subject_height_m, look, parts);
  const ViewContext view = make_view(camera, f.camera);
  double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
  bool any = false;
  for (const Box& b : parts) any = box_extent(view, b, x0, y0, x1, y1) || any;
  f.in_front = any;
  const double iw = camera.width_px, ih = camera.height_px;
  if (any) {
    f.raw_box_x = x0, f.raw_box_y = y0, f.raw_box_w = x1 - x0, f.raw_box_h = y1 - y0;
    const double cx0 = std::clamp(x0, 0.0, iw), cx1 = std::clamp(x1, 0.0, iw);
    const double cy0 = std::clamp(y0, 0.0, ih), cy1 = std::clamp(y1, 0.0, ih);
    f.box_x = cx0, f.box_y = cy0, f.box_w = cx1 - cx0, f.box_h = cy1 - cy0;
  }
  f.action_s = f.box_h / ih;

  // Visibility: body sample points inside the image and not behind a static object.
  int seen = 0, covered = 0;
  constexpr int kSamples = 7;
  const double fr[kSamples] = {0.05, 0.25, 0.45, 0.6, 0.72, 0.85, 0.95};
  for (double z : fr) {
    const Vec3 p(st.position_m.x(), st.position_m.y(), z * f.subject_height_m);
    Vec2 px;
    if (!camera.project(world_to_camera(f.camera, p), kNearPlaneM, px)) continue;
    if (px.x() < 0 || px.y() < 0 || px.x() >= iw || px.y() >= ih) continue;
    bool hidden = false;
    for (const Box& b : scene.objects) {
      if (ray_hits_box(f.camera.position_m, p - f.camera.position_m, b)) {
        hidden = true;
        break;
      }
    }
    ++(hidden ? covered : seen);
  }
  f.visible_fraction = static_cast<double>(seen) / kSamples;
  f.occluded_fraction = static_cast<double>(covered) / kSamples;
  f.visible = f.box_w > 0 && f.box_h > 0 && f.visible_fraction >= 0.5;
  return f;
}

}  // namespace imitfilm::sim
