// CAM-001..CAM-006 camera-motion estimation: subject localisation from a box, the constant-velocity
// Kalman filter, the ray search for the on-screen height, and the tracking controller.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "film/motion/camera_model.hpp"
#include "film/motion/subject_filter.hpp"
#include "film/motion/tracking_controller.hpp"
#include "film/motion/waypoint_planner.hpp"

namespace imitfilm::film {
namespace {

const Intrinsics kK = intrinsics_from_diagonal_fov(94.0 * 3.14159265358979 / 180.0, 640, 480);

TEST(CameraModel, CAM001_X3IntrinsicsAndProjectionRoundTrip) {
  // 94 deg diagonal over an 800 px diagonal: f = 400 / tan(47 deg) = 373.0 px.
  EXPECT_NEAR(kK.fx_px, 373.0, 0.5);
  const CameraPose pose{{0, 0, 10}, 0.7, -0.4};
  const CameraAxes ax = camera_axes(pose.yaw_rad, pose.pitch_rad);
  EXPECT_NEAR(norm(ax.up), 1.0, 1e-12);
  EXPECT_NEAR(dot(ax.up, ax.forward), 0.0, 1e-12);
  EXPECT_GT(ax.up.z, 0.0);
  double u, v, depth;
  const Vec3 pt = pose.position_m + 20.0 * ax.forward + 3.0 * ax.right + 1.0 * ax.up;
  ASSERT_TRUE(project(kK, pose, pt, u, v, depth));
  EXPECT_NEAR(depth, 20.0, 1e-9);
  EXPECT_GT(u, kK.cx_px);   // right of centre
  EXPECT_LT(v, kK.cy_px);   // above centre
  const Vec3 back = pose.position_m + depth * pixel_ray(kK, ax, u, v);
  EXPECT_NEAR(norm(back - pt), 0.0, 1e-9);
}

TEST(SubjectLocalisation, CAM002_BoxOfAKnownHeightGivesThePosition) {
  const double H = 1.75;
  for (double dist : {5.0, 12.0, 30.0}) {
    const Vec3 feet{dist, 2.0, 0.0};
    const CameraPose pose{{0, 0, 3}, 0.2, -0.25};
    double uh, vh, uf, vf, d;
    ASSERT_TRUE(project(kK, pose, {feet.x, feet.y, H}, uh, vh, d));
    ASSERT_TRUE(project(kK, pose, feet, uf, vf, d));
    const SubjectBox box{(uh + uf) / 2, (vh + vf) / 2, 0.3 * (vf - vh), vf - vh};
    Vec3 est;
    ASSERT_TRUE(localise_subject(kK, pose, box, H, est));
    // Exact up to the box's top and bottom lying on one image column (they nearly do).
    EXPECT_LT(norm(est - feet), 0.01 * dist) << dist;
  }
  Vec3 est;
  EXPECT_FALSE(localise_subject(kK, CameraPose{}, SubjectBox{320, 240, 10, 0.5}, 1.75, est));
  EXPECT_FALSE(localise_subject(kK, CameraPose{}, SubjectBox{NAN, 240, 10, 50}, 1.75, est));
  EXPECT_FALSE(localise_subject(kK, CameraPose{}, SubjectBox{9999, 240, 10, 50}, 1.75, est));
  // Cut off by the picture's bottom or top edge (or reaching past it): no position, whatever the
  // box says; a box just inside the margin still gives one.
  const CameraPose down{{0, 0, 6}, 0.0, -0.4};
  EXPECT_FALSE(localise_subject(kK, down, SubjectBox{320, 455, 20, 50}, 1.75, est));  // bottom at 480
  EXPECT_FALSE(localise_subject(kK, down, SubjectBox{320, 470, 20, 50}, 1.75, est));  // past it
  EXPECT_FALSE(localise_subject(kK, down, SubjectBox{320, 25, 20, 50}, 1.75, est));   // top at 0
  EXPECT_TRUE(localise_subject(kK, down, SubjectBox{320, 452, 20, 50}, 1.75, est));   // bottom at 477
  EXPECT_TRUE(localise_subject(kK, down, SubjectBox{320, 28, 20, 50}, 1.75, est));    // top at 3
}

TEST(SubjectKalman, CAM003_TracksAConstantVelocityWalkerThroughNoise) {
  SubjectKalman kf;
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 0.5);
  const Vec3 v{1.4, -0.6, 0.0};
  for (int i = 0; i < 80; ++i) {
    const double t = i * 0.25;
    const Vec3 truth{3.0 + v.x * t, 1.0 + v.y * t, 0.0};
    kf.update(0.25, true, {truth.x + noise(rng), truth.y + noise(rng), noise(rng) * 0.1});
  }
  EXPECT_NEAR(kf.velocity().x, 1.4, 0.3);
  EXPECT_NEAR(kf.velocity().y, -0.6, 0.3);
  const Vec3 pred = kf.predict(0.25);
  EXPECT_NEAR(pred.x, 3.0 + 1.4 * 20.0, 0.6);
  // Without measurements it coasts on its velocity.
  const Vec3 before = kf.position();
  kf.update(1.0, false, {});
  EXPECT_NEAR(kf.position().x - before.x, kf.velocity().x, 1e-9);
  // Non-finite measurements are ignored.
  kf.update(0.25, true, {NAN, 0, 0});
  EXPECT_TRUE(finite(kf.position()));
}

TEST(WaypointPlanner, CAM004_RaySearchReachesTheTargetOnScreenHeight) {
  PlannerConfig c;
  const CameraPose pose{{-20, 0, 3}, 0.0, 0.0};
  const Vec3 q{0, 0, 0.875};
  // Fly straight at the subject and ask for the height it has at 15 m: stops on the ray at 15 m.
  Action a;
  a.v[0] = 1.0;
  a.s = onscreen_height(kK, c.subject_height_m, 15.0);
  c.max_speed_m_s = 100.0;  // let the step reach it
  Waypoint wp = plan_waypoint(c, kK, pose, q, a);
  EXPECT_NEAR(norm(wp.position_m - q), 15.0, 1e-6);
  EXPECT_TRUE(wp.moved);
  // With the M100's speed limit, it goes only speed * step along the ray.
  c.max_speed_m_s = 8.0;
  wp = plan_waypoint(c, kK, pose, q, a);
  EXPECT_NEAR(norm(wp.position_m - pose.position_m), 2.0, 1e-9);
  // Yaw integrates w_z over the step; tilting up (w_y < 0) raises the gimbal.
  a.w[2] = 0.4;
  a.w[1] = -0.2;
  wp = plan_waypoint(c, kK, pose, q, a);
  EXPECT_NEAR(wp.yaw_rad, 0.1, 1e-12);
  EXPECT_NEAR(wp.gimbal_pitch_rad, 0.05, 1e-12);
  // v is in the heading frame: "left" while heading north (yaw pi/2) is west.
  const CameraPose north{{0, -20, 3}, 1.5707963267948966, 0.0};
  Action left;
  left.v[1] = 1.0;
  left.s = 0.05;  // further than now: moving sideways reaches it
  wp = plan_waypoint(c, kK, north, q, left);
  EXPECT_LT(wp.position_m.x, -1.0);
  EXPECT_NEAR(wp.position_m.y, -20.0, 1e-9);
}

TEST(WaypointPlanner, CAM005_GarbageActionsGiveFiniteWaypoints) {
  PlannerConfig c;
  const CameraPose pose{{5, 5, 10}, 1.0, -0.3};
  std::mt19937_64 rng(9);
  const double special[] = {NAN, INFINITY, -INFINITY, 1e308, 0.0};
  for (int i = 0; i < 10000; ++i) {
    Action a;
    for (double& x : a.w) x = special[rng() % 5];
    for (double& x : a.v) x = (rng() % 2) ? special[rng() % 5] : static_cast<double>(rng() % 100) - 50;
    a.s = special[rng() % 5];
    const Waypoint wp = plan_waypoint(c, kK, pose, {0, 0, 0.9}, a);
    ASSERT_TRUE(finite(wp.position_m) && finite(wp.yaw_rad) && finite(wp.gimbal_pitch_rad)) << i;
    ASSERT_LE(norm(wp.position_m - pose.position_m), c.max_speed_m_s * c.step_s + 1e-9);
  }
}

TEST(TrackingController, CAM006_ClosesTheGapByTheDueTime) {
  Waypoint wp;
  wp.position_m = {2, 0, 10};
  wp.yaw_rad = 0.5;
  wp.due_in_s = 0.25;
  const Setpoint s = track_waypoint(TrackingConfig{}, wp, 0.05, {1, 0, 10}, 0.0, 0.0);
  EXPECT_NEAR(s.vx_m_s, 1.0 / 0.2, 1e-9);
  EXPECT_GT(s.yaw_rate_rad_s, 0.0);
  // Yaw error is wrapped: +179 deg to -179 deg is a small positive turn.
  wp.yaw_rad = -3.12;
  const Setpoint w = track_waypoint(TrackingConfig{}, wp, 0.0, {2, 0, 10}, 3.12, 0.0);
  EXPECT_GT(w.yaw_rate_rad_s, 0.0);
  EXPECT_LT(w.yaw_rate_rad_s, 0.2);
}

}  // namespace
}  // namespace imitfilm::film
