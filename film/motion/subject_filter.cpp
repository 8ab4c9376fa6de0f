#include "film/motion/subject_filter.hpp"

namespace imitfilm::film {

bool localise_subject(const Intrinsics& k, const CameraPose& pose, const SubjectBox& box, double subject_height_m,
                      Vec3& feet_m) {
  if (!(box.h_px >= 2.0) || !(box.w_px >= 1.0) || !finite(box.cx_px) || !finite(box.cy_px) ||
      !(subject_height_m > 0.3) || box.cx_px < 0 || box.cy_px < 0 || box.cx_px > k.width_px ||
      box.cy_px > k.height_px) {
    return false;
  }
  // A box that reaches the picture's top or bottom edge has been cut off there: that edge is the
  // picture's, not the subject's head or feet, and taking it for them puts the subject too far
  // away (see the header).
  const double top = box.cy_px - box.h_px / 2.0, bottom = box.cy_px + box.h_px / 2.0;
  if (top < kBoxEdgeMarginPx || bottom > k.height_px - kBoxEdgeMarginPx) return false;
  // The subject is a vertical segment of known height whose top projects to the box's top edge and
  // whose feet to its bottom edge. With r_t and r_b the rays through those two points, the feet are
  // F = C + l r_b and the head C + m r_t = F + (0, 0, H); equal horizontal distance gives
  // m = l |r_b,h| / |r_t,h|, and the vertical equation then gives l. Exact for an upright subject,
  // whatever the camera's pitch (a box-height-only depth errs by the foreshortening).
  const CameraAxes axes = camera_axes(pose.yaw_rad, pose.pitch_rad);
  const Vec3 rt = pixel_ray(k, axes, box.cx_px, box.cy_px - box.h_px / 2.0);
  const Vec3 rb = pixel_ray(k, axes, box.cx_px, box.cy_px + box.h_px / 2.0);
  const double ht = horizontal_norm(rt);
  const double hb = horizontal_norm(rb);
  const double denom = ht > 1e-9 ? hb * rt.z / ht - rb.z : 0.0;
  if (denom > 1e-9) {
    const double l = subject_height_m / denom;
    feet_m = pose.position_m + l * rb;
  } else {
    // Looking (nearly) straight down: fall back to the box-height depth along the optical axis.
    const double depth = k.fy_px * subject_height_m / box.h_px;
    const Vec3 centre = pose.position_m + depth * pixel_ray(k, axes, box.cx_px, box.cy_px);
    feet_m = {centre.x, centre.y, centre.z - subject_height_m / 2.0};
  }
  return finite(feet_m);
}

void SubjectKalman::update(double dt_s, bool have_measurement, Vec3 measured_m) {
  const double z[3] = {measured_m.x, measured_m.y, measured_m.z};
  if (!initialised_) {
    if (!have_measurement || !finite(measured_m)) return;
    for (int i = 0; i < 3; ++i) {
      axis_[i] = Axis{z[i], 0.0, config_.meas_noise_m * config_.meas_noise_m, 0.0, 4.0};
    }
    initialised_ = true;
    return;
  }
  if (!(dt_s > 0) || dt_s > 10.0) dt_s = 0.0;
  const double q = config_.accel_noise_m_s2 * config_.accel_noise_m_s2;
  const double r = config_.meas_noise_m * config_.meas_noise_m;
  const bool use = have_measurement && finite(measured_m);
  for (int i = 0; i < 3; ++i) {
    Axis& a = axis_[i];
    // Predict: x = F x, P = F P F' + Q.
    a.p = a.p + dt_s * a.v;
    const double ppp = a.ppp + 2.0 * dt_s * a.ppv + dt_s * dt_s * a.pvv + q * dt_s * dt_s * dt_s / 3.0;
    const double ppv = a.ppv + dt_s * a.pvv + q * dt_s * dt_s / 2.0;
    const double pvv = a.pvv + q * dt_s;
    a.ppp = ppp;
    a.ppv = ppv;
    a.pvv = pvv;
    if (!use) continue;
    // Update with H = [1 0].
    const double s = a.ppp + r;
    const double kp = a.ppp / s;
    const double kv = a.ppv / s;
    const double innovation = z[i] - a.p;
    a.p += kp * innovation;
    a.v += kv * innovation;
    const double n_ppp = (1.0 - kp) * a.ppp;
    const double n_ppv = (1.0 - kp) * a.ppv;
    const double n_pvv = a.pvv - kv * a.ppv;
    a.ppp = n_ppp;
    a.ppv = n_ppv;
    a.pvv = n_pvv;
    if (a.v > config_.max_speed_m_s) a.v = config_.max_speed_m_s;
    if (a.v < -config_.max_speed_m_s) a.v = -config_.max_speed_m_s;
  }
}

Vec3 SubjectKalman::predict(double ahead_s) const {
  return {axis_[0].p + ahead_s * axis_[0].v, axis_[1].p + ahead_s * axis_[1].v, axis_[2].p + ahead_s * axis_[2].v};
}

}  // namespace imitfilm::film
