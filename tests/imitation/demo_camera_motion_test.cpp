// IMT-070..IMT-074: the demo camera's action estimated from the motion field alone
// (tools/imitation/demo_camera_motion.hpp), on motion fields made from known camera motion over a
// ground plane with the motion-field equations, and on a rendered demo against its labels.
#include "tools/imitation/demo_camera_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "sim/geometry/camera.hpp"

namespace imitfilm::imitation {
namespace {

struct TrueMotion {
  Eigen::Vector3d w_h;  // rad/s, heading frame
  Eigen::Vector3d v_h;  // m/s, heading frame
  double pitch_rad;
  double height_m = 5.0;
};

// Camera axes in the heading frame (sim/README.md, "Frames"): x right, y down, z optical.
void camera_axes(double pitch, Eigen::Vector3d& xc, Eigen::Vector3d& yc, Eigen::Vector3d& zc) {
  xc = {0, -1, 0};
  yc = {std::sin(pitch), 0, -std::cos(pitch)};
  zc = {std::cos(pitch), 0, std::sin(pitch)};
}

// One frame's 8 x 8 motion field (image widths / heights per second) of a camera moving over the
// ground plane; rays above the horizon see a far backdrop at 80 m. `skip` cells report no tracks.
std::vector<float> motion_field(const TrueMotion& m, int skip = 0) {
  const double f = sim::PinholeCamera::zenmuse_x3_640x480().fx_px;
  Eigen::Vector3d xc, yc, zc;
  camera_axes(m.pitch_rad, xc, yc, zc);
  const Eigen::Vector3d t(xc.dot(m.v_h), yc.dot(m.v_h), zc.dot(m.v_h));
  const Eigen::Vector3d w(xc.dot(m.w_h), yc.dot(m.w_h), zc.dot(m.w_h));
  std::vector<float> bg(128, 0.0f);
  for (int cell = skip; cell < 64; ++cell) {
    const int r = cell / 8, c = cell % 8;
    const double x = ((c + 0.5) * 80.0 - 0.5 - 319.5) / f, y = ((r + 0.5) * 60.0 - 0.5 - 239.5) / f;
    const Eigen::Vector3d ray_h = x * xc + y * yc + zc;
    const double depth = ray_h.z() < -1e-3 ? std::min(80.0, m.height_m / -ray_h.z()) : 80.0;
    const double fx = (-t.x() + x * t.z()) / depth + w.x() * x * y - w.y() * (1 + x * x) + w.z() * y;
    const double fy = (-t.y() + y * t.z()) / depth + w.x() * (1 + y * y) - w.y() * x * y - w.z() * x;
    bg[2 * cell] = static_cast<float>(fx * f / 640.0);
    bg[2 * cell + 1] = static_cast<float>(fy * f / 480.0);
  }
  return bg;
}

// A demo of `frames` identical frames of that motion; the FG box height is 0.2.
DemoCameraMotion estimate(const TrueMotion& m, int frames = 24) {
  std::vector<float> fg, bg;
  for (int k = 0; k < frames; ++k) {
    const float box[6] = {0.5f, 0.5f, 0.1f, 0.2f, 0.0f, 1.0f};
    fg.insert(fg.end(), box, box + 6);
    const std::vector<float> field = motion_field(m);
    bg.insert(bg.end(), field.begin(), field.end());
  }
  return estimate_demo_camera_motion(fg, bg, frames);
}

// IMT-070: an orbit-like motion (sideways, turning) at a -25 degree tilt: the yaw rate, the tilt read
// from the turning, and the direction of travel come back.
TEST(DemoCameraMotion, IMT070_ATurningSidewaysCameraIsRecovered) {
  const TrueMotion m{{0, 0, 0.3}, {0.5, -3.0, 0.0}, -25.0 * sim::kPi / 180.0};
  const DemoCameraMotion d = estimate(m);
  const float* a = d.action.data() + 12 * 7;
  EXPECT_NEAR(a[2], 0.3, 0.01);
  EXPECT_NEAR(a[1], 0.0, 0.01);
  EXPECT_EQ(a[0], 0.0f);
  EXPECT_TRUE(d.tilt_seen[12]);
  EXPECT_NEAR(d.pitch_rad[12], m.pitch_rad, 0.02);
  const Eigen::Vector3d v(a[3], a[4], a[5]);
  EXPECT_NEAR(v.norm(), 1.0, 1e-4);
  EXPECT_GT(v.dot(m.v_h.normalized()), std::cos(3.0 * sim::kPi / 180.0));
  EXPECT_FLOAT_EQ(a[6], 0.2f);
}

// IMT-071: the sign of travel comes from positive depths: flying backwards (a super-dolly) reads as
// backwards, forwards as forwards; and a gimbal tilting up reads as w.y < 0.
TEST(DemoCameraMotion, IMT071_BackwardsIsNotForwards) {
  const TrueMotion back{{0, -0.1, 0}, {-4.0, 0.0, 0.0}, -0.2};
  const DemoCameraMotion d = estimate(back);
  const float* a = d.action.data() + 8 * 7;
  EXPECT_LT(a[3], -0.95f);
  EXPECT_NEAR(a[1], -0.1, 0.01);
  const TrueMotion fwd{{0, 0, 0}, {4.0, 0.0, 0.0}, -0.2};
  EXPECT_GT(estimate(fwd).action[8 * 7 + 3], 0.95f);
}

// IMT-072: a camera flying level without turning shows its tilt by its direction of travel (on the
// horizon); one that neither turns nor travels (hovering, the gimbal tilting) does not: the default
// is assumed and flagged as such.
TEST(DemoCameraMotion, IMT072_TheTiltComesFromTravelOrIsTheDefault) {
  const TrueMotion level{{0, 0, 0}, {3.0, 1.0, 0.0}, -0.4};
  const DemoCameraMotion d = estimate(level);
  EXPECT_TRUE(d.tilt_seen[10]);
  EXPECT_NEAR(d.pitch_rad[10], -0.4, 0.02);
  EXPECT_NEAR(d.action[10 * 7 + 2], 0.0, 0.01);
  const Eigen::Vector3d v(d.action[10 * 7 + 3], d.action[10 * 7 + 4], d.action[10 * 7 + 5]);
  EXPECT_GT(v.dot(level.v_h.normalized()), std::cos(3.0 * sim::kPi / 180.0));
  const DemoCameraMotion hover = estimate({{0, 0.2, 0}, {0, 0, 0}, -0.6});
  EXPECT_FALSE(hover.tilt_seen[10]);
  EXPECT_FLOAT_EQ(hover.pitch_rad[10], static_cast<float>(kDefaultPitchRad));
  EXPECT_NEAR(hover.action[10 * 7 + 1], 0.2, 0.01);
}

// IMT-073: a hovering camera that only turns has no direction of travel (v = 0, as the labels give a
// camera slower than 1 mm/s), and its yaw rate still comes back.
TEST(DemoCameraMotion, IMT073_AHoveringCameraHasNoDirection) {
  const DemoCameraMotion d = estimate({{0, 0, -0.4}, {0, 0, 0}, -0.3});
  const float* a = d.action.data() + 10 * 7;
  EXPECT_NEAR(a[2], -0.4, 0.01);
  EXPECT_EQ(a[3], 0.0f);
  EXPECT_EQ(a[4], 0.0f);
  EXPECT_EQ(a[5], 0.0f);
}

// IMT-074: too few cells with tracks (a blank picture) give no estimate, not a guess, unless the
// frames either side add enough; inputs too short give zeros; frame 0 (no motion field) takes frame
// 1's motion.
TEST(DemoCameraMotion, IMT074_TooLittleMotionGivesNoGuess) {
  const TrueMotion m{{0, 0, 0.3}, {3, 0, 0}, -0.3};
  const std::vector<float> four_cells = motion_field(m, 64 - 4);
  const float* one[1] = {four_cells.data()};
  EXPECT_FALSE(solve_camera_frame_motion(one, 1).ok);
  const float* three[3] = {four_cells.data(), four_cells.data(), four_cells.data()};
  const CameraFrameMotion pooled = solve_camera_frame_motion(three, 3);
  EXPECT_TRUE(pooled.ok);
  EXPECT_NEAR(pooled.w[1], -0.3 * std::cos(-0.3), 0.02);  // the yaw seen about the camera's y (down) axis
  const std::vector<float> fg(6 * 4, 0.0f), bg(128 * 3, 0.0f);
  const DemoCameraMotion short_bg = estimate_demo_camera_motion(fg, bg, 4);
  for (float v : short_bg.action) EXPECT_EQ(v, 0.0f);
  const std::vector<float> blank(128 * 4, 0.0f);
  const DemoCameraMotion no_tracks = estimate_demo_camera_motion(fg, blank, 4);
  for (std::size_t k = 0; k < no_tracks.action.size(); ++k) {
    if (k % 7 != 6) {
      EXPECT_EQ(no_tracks.action[k], 0.0f);
    }
  }
  const DemoCameraMotion d = estimate(m, 4);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(d.action[k], d.action[7 + k]);
}

}  // namespace
}  // namespace imitfilm::imitation
