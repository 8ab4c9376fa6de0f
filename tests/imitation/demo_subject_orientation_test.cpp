// IMT-076..IMT-079: the subject's orientation relative to the camera from its travel
// (tools/imitation/demo_subject_orientation.hpp), on boxes projected from known ground tracks.
#include "tools/imitation/demo_subject_orientation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "sim/geometry/camera.hpp"

namespace imitfilm::imitation {
namespace {

constexpr double kFps = 4.0;
constexpr double kPitch = -0.4;

// A camera at height 1 (the unit), yaw 0 (heading = world x), tilted by kPitch, moving along world
// x at `cam_speed` heights per second; the subject's feet start at `feet0` and move at `feet_vel`.
// Returns the FG boxes (bottom centre on the feet) and the camera motion the estimator would see.
struct Scene {
  std::vector<float> fg;
  DemoCameraMotion camera;
  int frames = 0;
};

Scene make_scene(Eigen::Vector2d feet0, Eigen::Vector2d feet_vel, double cam_speed, int frames = 40) {
  const double f = sim::PinholeCamera::zenmuse_x3_640x480().fx_px;
  const Eigen::Vector3d xc(0, -1, 0), yc(std::sin(kPitch), 0, -std::cos(kPitch)), zc(std::cos(kPitch), 0, std::sin(kPitch));
  Scene s;
  s.frames = frames;
  s.camera.action.assign(static_cast<std::size_t>(frames) * 7, 0.0f);
  s.camera.pitch_rad.assign(static_cast<std::size_t>(frames), static_cast<float>(kPitch));
  s.camera.tilt_seen.assign(static_cast<std::size_t>(frames), 1);
  s.camera.speed_over_height.assign(static_cast<std::size_t>(frames), static_cast<float>(cam_speed));
  for (int t = 0; t < frames; ++t) {
    const double ts = t / kFps;
    const Eigen::Vector2d cam(cam_speed * ts, 0.0), feet = feet0 + feet_vel * ts;
    const Eigen::Vector3d d(feet.x() - cam.x(), feet.y() - cam.y(), -1.0);
    const double u = 319.5 + f * d.dot(xc) / d.dot(zc), v = 239.5 + f * d.dot(yc) / d.dot(zc);
    const float box[6] = {static_cast<float>(u / 640.0), static_cast<float>(v / 480.0 - 0.05), 0.04f, 0.1f, 0.0f, 1.0f};
    s.fg.insert(s.fg.end(), box, box + 6);
    if (cam_speed > 0) s.camera.action[static_cast<std::size_t>(t) * 7 + 3] = 1.0f;  // v forward
  }
  return s;
}

double phi_at(const SubjectOrientation& o, int t) { return std::atan2(o.orient[static_cast<std::size_t>(t) * 2], o.orient[static_cast<std::size_t>(t) * 2 + 1]); }

// IMT-076: a subject walking straight at a hovering camera faces it (phi 0); walking away shows its
// back (phi pi).
TEST(DemoSubjectOrientation, IMT076_TowardsFacesAwayShowsTheBack) {
  const Scene towards = make_scene({8, 0}, {-0.2, 0}, 0.0);
  const SubjectOrientation a = estimate_subject_orientation(towards.fg, towards.camera, towards.frames, kFps);
  EXPECT_TRUE(a.known[20]);
  EXPECT_NEAR(phi_at(a, 20), 0.0, 0.05);
  const Scene away = make_scene({4, 0}, {0.2, 0}, 0.0);
  const SubjectOrientation b = estimate_subject_orientation(away.fg, away.camera, away.frames, kFps);
  EXPECT_NEAR(std::abs(phi_at(b, 20)), sim::kPi, 0.05);
}

// IMT-077: crossing the picture, the sign follows sim/README.md's phi = subject yaw - bearing from
// the subject to the camera: walking to the camera's left (world +y, bearing to the camera pi) is
// phi = pi/2 - pi = -pi/2.
TEST(DemoSubjectOrientation, IMT077_CrossingHasTheRightSide) {
  const Scene left = make_scene({6, 0}, {0, 0.25}, 0.0);
  const SubjectOrientation o = estimate_subject_orientation(left.fg, left.camera, left.frames, kFps);
  const Eigen::Vector2d feet(6, 0.25 * 20 / kFps);
  const double expected = sim::wrap_angle(sim::kPi / 2 - std::atan2(-feet.y(), -feet.x()));
  EXPECT_NEAR(phi_at(o, 20), expected, 0.05);
  EXPECT_LT(phi_at(o, 20), 0.0);
}

// IMT-078: the camera's own travel is taken out: a camera following a walking subject at its pace
// sees it stand still in the picture, and its back (phi pi); without the camera's speed the subject
// would seem to stand, and nothing would be known.
TEST(DemoSubjectOrientation, IMT078_TheCamerasTravelIsTakenOut) {
  const Scene follow = make_scene({5, 0}, {0.3, 0}, 0.3);
  const SubjectOrientation o = estimate_subject_orientation(follow.fg, follow.camera, follow.frames, kFps);
  EXPECT_TRUE(o.known[20]);
  EXPECT_NEAR(std::abs(phi_at(o, 20)), sim::kPi, 0.05);
  Scene blind = follow;
  blind.camera.speed_over_height.assign(blind.camera.speed_over_height.size(), 0.0f);
  const SubjectOrientation n = estimate_subject_orientation(blind.fg, blind.camera, blind.frames, kFps);
  for (unsigned char k : n.known) EXPECT_EQ(k, 0);
}

// IMT-079: a standing subject, an empty box or input too short: not known, taken as facing (0, 1);
// frames before the first known one take its value.
TEST(DemoSubjectOrientation, IMT079_UnknownIsFacingAndTheStartTakesTheFirstKnown) {
  const Scene stand = make_scene({6, 1}, {0, 0}, 0.0);
  const SubjectOrientation o = estimate_subject_orientation(stand.fg, stand.camera, stand.frames, kFps);
  for (std::size_t t = 0; t < o.known.size(); ++t) {
    EXPECT_EQ(o.known[t], 0);
    EXPECT_EQ(o.orient[t * 2], 0.0f);
    EXPECT_EQ(o.orient[t * 2 + 1], 1.0f);
  }
  const SubjectOrientation none = estimate_subject_orientation({}, stand.camera, stand.frames, kFps);
  EXPECT_EQ(none.orient[1], 1.0f);
  Scene away = make_scene({4, 0}, {0.2, 0}, 0.0);
  for (int t = 0; t < 10; ++t) away.fg[static_cast<std::size_t>(t) * 6 + 2] = away.fg[static_cast<std::size_t>(t) * 6 + 3] = 0.0f;
  const SubjectOrientation b = estimate_subject_orientation(away.fg, away.camera, away.frames, kFps);
  ASSERT_FALSE(b.known[0]);
  ASSERT_TRUE(b.known[20]);
  EXPECT_NEAR(std::abs(phi_at(b, 0)), sim::kPi, 0.05);
  std::vector<float> fg = away.fg;
  apply_estimated_orientation(fg, away.camera, away.frames, kFps);
  EXPECT_FLOAT_EQ(fg[20 * 6 + 5], b.orient[20 * 2 + 1]);
  EXPECT_FLOAT_EQ(fg[20 * 6 + 3], away.fg[20 * 6 + 3]);  // the box is left as it was
}

}  // namespace
}  // namespace imitfilm::imitation
