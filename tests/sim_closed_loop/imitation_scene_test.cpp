// ImitationScene: the new scene of an imitation flight. SCL-010..014.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "sim/closed_loop/imitation_scene.hpp"
#include "sim/groundtruth/frame_truth.hpp"

using namespace imitfilm::sim;

namespace {

ImitationSceneSpec spec(std::uint64_t seed, double duration_s = 20.0) {
  ImitationSceneSpec s;
  s.seed = seed;
  s.duration_s = duration_s;
  s.scene.ground_size_px = 256;  // the texture does not matter here; keeps the tests fast
  return s;
}

// Horizontal distance from a point to a box's footprint (an oriented rectangle).
double footprint_distance(const Box& b, const Vec2& p) {
  const Vec2 d = p - b.centre_m;
  const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
  const double lx = std::abs(c * d.x() + s * d.y()) - b.half_length_m;
  const double ly = std::abs(-s * d.x() + c * d.y()) - b.half_width_m;
  return std::hypot(std::max(0.0, lx), std::max(0.0, ly));
}

FrameTruth truth_from(const ImitationScene& sc, const CameraPose& pose, double t) {
  return frame_truth_at(sc.scene(), sc.subject(), sc.look(), sc.camera(), [&](double) { return pose; }, 0, t,
                        Style::kOrbiting, 0);
}

}  // namespace

TEST(ImitationScene, SCL_010_SameSeedSameWorldOtherSeedsDiffer) {
  const ImitationScene a(spec(5)), b(spec(5)), c(spec(6));
  EXPECT_EQ(a.start_pose().position_m, b.start_pose().position_m);
  EXPECT_EQ(a.start_pose().yaw_rad, b.start_pose().yaw_rad);
  EXPECT_EQ(a.start_pose().pitch_rad, b.start_pose().pitch_rad);
  EXPECT_EQ(a.subject_height_m(), b.subject_height_m());
  ASSERT_EQ(a.scene().objects.size(), b.scene().objects.size());
  for (double t = 0; t <= 20; t += 0.5) {
    EXPECT_EQ(a.subject().at(t).position_m, b.subject().at(t).position_m);
    EXPECT_EQ(a.subject().at(t).yaw_rad, b.subject().at(t).yaw_rad);
  }
  EXPECT_NE(a.start_pose().position_m, c.start_pose().position_m);
  EXPECT_NE(a.subject().at(10).position_m, c.subject().at(10).position_m);
  EXPECT_EQ(a.duration_s(), 20.0);
}

TEST(ImitationScene, SCL_011_StartPoseFramesTheSubject) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const ImitationScene sc(spec(seed));
    const CameraPose p = sc.start_pose();
    const Vec3 feet = sc.subject().at(0).position_m;
    const double d = std::hypot(p.position_m.x() - feet.x(), p.position_m.y() - feet.y());
    EXPECT_GE(d, 7.0) << seed;
    EXPECT_LE(d, 10.0) << seed;
    EXPECT_GE(p.position_m.z(), 3.0) << seed;
    EXPECT_LE(p.position_m.z(), 5.0) << seed;
    EXPECT_EQ(p.roll_rad, 0.0);
    EXPECT_LT(p.pitch_rad, 0.0) << seed;  // looking down at the subject
    EXPECT_GT(p.pitch_rad, -kPi / 2) << seed;
    const FrameTruth f = truth_from(sc, p, 0.0);
    ASSERT_TRUE(f.visible) << seed << " visible fraction " << f.visible_fraction;
    EXPECT_EQ(f.visible_fraction, 1.0) << seed;
    const double cx = f.box_x + 0.5 * f.box_w, cy = f.box_y + 0.5 * f.box_h;
    EXPECT_NEAR(cx, sc.camera().cx_px, 8.0) << seed;
    EXPECT_NEAR(cy, sc.camera().cy_px, 15.0) << seed;  // mid-body: the box's vertical middle, in perspective
    EXPECT_GT(f.box_h, 40.0) << seed;
  }
}

TEST(ImitationScene, SCL_012_ObstaclesKeptClearOfThePathButBackgroundRemains) {
  double worst = 1e9;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const ImitationScene sc(spec(seed));
    ASSERT_GT(sc.scene().objects.size(), 20u) << seed;  // trees, poles, buildings for the motion field
    double nearest = 1e9;
    for (double t = -1.0; t <= sc.duration_s() + 1.0; t += 0.05) {
      const Vec2 s = sc.subject().at(t).position_m.head<2>();
      for (const Box& b : sc.scene().objects) nearest = std::min(nearest, footprint_distance(b, s));
    }
    EXPECT_GE(nearest, 3.0) << seed;
    // The drone's zone (12 m rings) is clear too; what stays lies within the ground's +-90 m.
    EXPECT_GE(nearest, 12.0) << seed;
    worst = std::min(worst, nearest);
    // The start pose: nothing within 3 m of it.
    for (const Box& b : sc.scene().objects) {
      EXPECT_GE(footprint_distance(b, sc.start_pose().position_m.head<2>()), 3.0) << seed;
    }
    int within_60 = 0;
    for (const Box& b : sc.scene().objects) {
      within_60 += footprint_distance(b, sc.subject().at(0).position_m.head<2>()) < 60.0 ? 1 : 0;
    }
    EXPECT_GT(within_60, 5) << seed;
  }
  std::printf("nearest obstacle to the subject's path over 6 seeds: %.2f m\n", worst);
}

TEST(ImitationScene, SCL_013_SubjectKeepsWalkingAndDurationIsChecked) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const ImitationScene sc(spec(seed, 30.0));
    EXPECT_GE(sc.subject_height_m(), 1.6);
    EXPECT_LE(sc.subject_height_m(), 1.9);
    for (double t = 0; t <= 30.0; t += 0.25) {
      const double v = sc.subject().at(t).speed_m_s;
      EXPECT_GE(v, 0.9) << seed << " t " << t;  // walking: 1.0-1.7 m/s, never stopped
      EXPECT_LE(v, 1.8) << seed << " t " << t;  // never running
    }
  }
  EXPECT_THROW(ImitationScene(spec(1, 0.5)), std::invalid_argument);
  EXPECT_THROW(ImitationScene(spec(1, 601.0)), std::invalid_argument);
  EXPECT_THROW(ImitationScene(spec(1, std::nan(""))), std::invalid_argument);
  EXPECT_NO_THROW(ImitationScene(spec(1, 1.0)));
}

TEST(ImitationScene, SCL_014_ASubjectBehindABuildingIsHiddenByTheSceneOneOutOfViewIsNot) {
  const ImitationScene sc(spec(3));
  const CameraPose p = sc.start_pose();
  const FrameTruth clear = truth_from(sc, p, 0.0);
  ASSERT_TRUE(clear.visible);
  EXPECT_EQ(clear.occluded_fraction, 0.0);
  EXPECT_FALSE(hidden_by_scene(clear));
  // A building halfway between the camera and the subject's feet.
  Scene walled = sc.scene();
  const Vec3 feet = sc.subject().at(0.0).position_m;
  Box wall;
  wall.centre_m = 0.5 * (p.position_m.head<2>() + feet.head<2>());
  wall.yaw_rad = std::atan2(feet.y() - p.position_m.y(), feet.x() - p.position_m.x());
  wall.half_length_m = 0.5;
  wall.half_width_m = 6.0;
  wall.z_max_m = 20.0;
  walled.objects.push_back(wall);
  const FrameTruth behind = frame_truth_at(walled, sc.subject(), sc.look(), sc.camera(), [&](double) { return p; }, 0,
                                           0.0, Style::kOrbiting, 0);
  EXPECT_FALSE(behind.visible);
  EXPECT_EQ(behind.visible_fraction, 0.0);
  EXPECT_EQ(behind.occluded_fraction, 1.0);
  EXPECT_GT(behind.box_h, 40.0);  // still where the picture would show it
  EXPECT_TRUE(hidden_by_scene(behind));
  // The camera turned away: not visible, and not the scene's doing.
  CameraPose away = p;
  away.yaw_rad += kPi;
  const FrameTruth elsewhere = truth_from(sc, away, 0.0);
  EXPECT_FALSE(elsewhere.visible);
  EXPECT_EQ(elsewhere.occluded_fraction, 0.0);
  EXPECT_FALSE(hidden_by_scene(elsewhere));
}
