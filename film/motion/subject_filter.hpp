#pragma once
// Subject localisation and prediction (DESIGN.md section 7, after Lim et al.): the subject's known
// height and its box give its depth; the box centre's ray gives its direction; a constant-velocity
// Kalman filter smooths the position and predicts it to the next step.

#include "film/geometry.hpp"
#include "film/motion/camera_model.hpp"

namespace imitfilm::film {

struct SubjectBox {
  double cx_px = 0, cy_px = 0, w_px = 0, h_px = 0;
};

// The subject's feet in the world from its box; false when the box is degenerate or off-image, or
// when it reaches within kBoxEdgeMarginPx of the picture's top or bottom: a subject leaving the
// bottom of the picture under a fly-through's pass was placed farther ahead every frame, its
// filter learnt the drone's own speed (about 4 m/s), and the predicted subject ran away, so the
// look back after the pass (film/app/shot_planner.hpp) turned to the wrong place. Without a
// measurement the filter predicts on (mixed closed loop: 6 -> 7 of 13 segments right; the
// single-style flights unchanged).
inline constexpr double kBoxEdgeMarginPx = 2.0;
bool localise_subject(const Intrinsics& k, const CameraPose& pose, const SubjectBox& box, double subject_height_m,
                      Vec3& feet_m);

// A constant-velocity Kalman filter, one independent (position, velocity) filter per axis: the
// axes do not couple under a white-acceleration model, and 2x2 algebra keeps it exact and small.
class SubjectKalman {
 public:
  struct Config {
    double accel_noise_m_s2 = 1.5;   // white acceleration spectral density (a walking or running person)
    double meas_noise_m = 0.6;       // localisation noise (grows with distance; a fixed value is enough here)
    double max_speed_m_s = 12.0;     // a faster estimate is clamped (a person does not run faster)
  };
  SubjectKalman() = default;
  explicit SubjectKalman(const Config& c) : config_(c) {}
  void reset() { initialised_ = false; }
  bool initialised() const { return initialised_; }
  // Advances the state by dt, then folds in a measurement (when `have_measurement`).
  void update(double dt_s, bool have_measurement, Vec3 measured_m);
  Vec3 position() const { return {axis_[0].p, axis_[1].p, axis_[2].p}; }
  Vec3 velocity() const { return {axis_[0].v, axis_[1].v, axis_[2].v}; }
  Vec3 predict(double ahead_s) const;

 private:
  struct Axis {
    double p = 0, v = 0;
    double ppp = 0, ppv = 0, pvv = 0;  // covariance [[ppp, ppv], [ppv, pvv]]
  };
  Config config_{};
  Axis axis_[3];
  bool initialised_ = false;
};

}  // namespace imitfilm::film
