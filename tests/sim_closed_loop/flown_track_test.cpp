// FlownTrack and the ground truth of a flown trajectory. SCL-020..023.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "sim/closed_loop/flown_track.hpp"
#include "sim/dataset/clip.hpp"
#include "sim/stylecheck/style_check.hpp"
#include "sim/trajectories/aim.hpp"

using namespace imitfilm::sim;

namespace {

CameraPose pose(double x, double y, double z, double yaw, double pitch) {
  CameraPose c;
  c.position_m = Vec3(x, y, z);
  c.yaw_rad = yaw;
  c.pitch_rad = pitch;
  return c;
}

ImitationSceneSpec spec(std::uint64_t seed) {
  ImitationSceneSpec s;
  s.seed = seed;
  s.duration_s = 20.0;
  s.scene.ground_size_px = 256;
  return s;
}

// A hand-built orbit: radius 8 m around the subject's position, 4 m up, one turn in 20 s, facing the
// subject's mid-body; sampled at 10 Hz like a flight log.
FlownTrack orbit_track(const ImitationScene& sc) {
  FlownTrack track;
  const double theta0 = 0.7;
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.1 * k;
    const Vec3 s = sc.subject().at(t).position_m;
    const double th = theta0 + 2.0 * kPi * t / 20.0;
    const Vec3 cam(s.x() + 8.0 * std::cos(th), s.y() + 8.0 * std::sin(th), 4.0);
    track.add(t, aim_at(cam, Vec3(s.x(), s.y(), 0.5 * sc.subject_height_m()), Framing{}));
  }
  return track;
}

}  // namespace

TEST(FlownTrack, SCL_020_LinearInterpolationClampedAtTheEnds) {
  FlownTrack tr;
  EXPECT_TRUE(tr.empty());
  EXPECT_THROW(tr.at(0.0), std::logic_error);
  tr.add(1.0, pose(0, 0, 2, 0.1, -0.2));
  tr.add(2.0, pose(4, -2, 4, 0.5, -0.4));
  tr.add(4.0, pose(4, 2, 4, 0.5, 0.0));
  EXPECT_EQ(tr.size(), 3u);
  EXPECT_EQ(tr.start_s(), 1.0);
  EXPECT_EQ(tr.end_s(), 4.0);
  CameraPose p = tr.at(1.25);
  EXPECT_NEAR(p.position_m.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.position_m.y(), -0.5, 1e-12);
  EXPECT_NEAR(p.position_m.z(), 2.5, 1e-12);
  EXPECT_NEAR(p.yaw_rad, 0.2, 1e-12);
  EXPECT_NEAR(p.pitch_rad, -0.25, 1e-12);
  p = tr.at(3.0);
  EXPECT_NEAR(p.position_m.y(), 0.0, 1e-12);
  EXPECT_NEAR(p.pitch_rad, -0.2, 1e-12);
  EXPECT_EQ(tr.at(2.0).position_m, Vec3(4, -2, 4));  // exactly at a sample
  EXPECT_EQ(tr.at(-5.0).position_m, Vec3(0, 0, 2));  // clamped
  EXPECT_EQ(tr.at(9.0).position_m, Vec3(4, 2, 4));
  // Not strictly increasing, or not finite: ignored and counted.
  tr.add(4.0, pose(9, 9, 9, 0, 0));
  tr.add(3.0, pose(9, 9, 9, 0, 0));
  tr.add(std::numeric_limits<double>::quiet_NaN(), pose(9, 9, 9, 0, 0));
  EXPECT_EQ(tr.size(), 3u);
  EXPECT_EQ(tr.rejected(), 3u);
  EXPECT_EQ(tr.at(9.0).position_m, Vec3(4, 2, 4));
}

TEST(FlownTrack, SCL_021_YawTakesTheShorterArcAcrossPi) {
  FlownTrack tr;
  tr.add(0.0, pose(0, 0, 0, 3.0, 0));
  tr.add(1.0, pose(0, 0, 0, -3.0, 0));  // 0.283 rad counter-clockwise through pi, not 6 rad clockwise
  tr.add(2.0, pose(0, 0, 0, 3.0, 0));
  EXPECT_NEAR(std::abs(tr.at(0.5).yaw_rad), kPi, 1e-9);
  EXPECT_NEAR(tr.at(0.25).yaw_rad, 3.0 + 0.25 * (2 * kPi - 6.0), 1e-12);
  EXPECT_NEAR(tr.at(0.75).yaw_rad, wrap_angle(3.0 + 0.75 * (2 * kPi - 6.0)), 1e-12);
  EXPECT_LT(tr.at(0.75).yaw_rad, -3.0 + 1e-9);  // wrapped to (-pi, pi]
  EXPECT_NEAR(std::abs(tr.at(1.5).yaw_rad), kPi, 1e-9);
  for (double t = 0; t <= 2.0; t += 0.01) EXPECT_GE(std::abs(tr.at(t).yaw_rad), 3.0 - 1e-12) << t;
}

TEST(FlownTrack, SCL_022_OrbitAroundTheSubjectPassesOrbitingAndFailsFollow) {
  const ImitationScene sc(spec(3));
  const FlownTrack track = orbit_track(sc);
  std::vector<double> times;
  std::vector<Style> styles;
  for (int i = 0; i < 80; ++i) {
    times.push_back(i / 4.0);
    styles.push_back(Style::kOrbiting);
  }
  const std::vector<FrameTruth> truths = flight_truths(sc, track, times, styles);
  ASSERT_EQ(truths.size(), 80u);
  for (std::size_t i = 0; i < truths.size(); ++i) {
    EXPECT_EQ(truths[i].index, static_cast<int>(i));
    EXPECT_EQ(truths[i].style, Style::kOrbiting);
    EXPECT_EQ(truths[i].segment, 0);
    EXPECT_TRUE(truths[i].visible) << i;
    // The action comes from the track: an orbit moves sideways, with a yaw rate of one turn in 20 s
    // plus the subject's own motion.
    EXPECT_GT(truths[i].action_w_rad_s.z(), 0.05) << i;
  }
  const StyleCheck orbit = check_style(truths, Style::kOrbiting, sc.camera());
  EXPECT_TRUE(orbit.pass) << orbit.summary();
  const StyleCheck follow = check_style(truths, Style::kFollow, sc.camera());
  EXPECT_FALSE(follow.pass) << follow.summary();
  std::printf("orbit: %s\nfollow: %s\n", orbit.summary().c_str(), follow.summary().c_str());

  // The same truths as frame_truth_at() on the track; segments count the style changes.
  styles[40] = styles[41] = Style::kFollow;
  const std::vector<FrameTruth> mixed = flight_truths(sc, track, times, styles);
  EXPECT_EQ(mixed[39].segment, 0);
  EXPECT_EQ(mixed[40].segment, 1);
  EXPECT_EQ(mixed[40].style, Style::kFollow);
  EXPECT_EQ(mixed[42].segment, 2);
  EXPECT_EQ(mixed[42].style, Style::kOrbiting);
  EXPECT_EQ(mixed[42].box_h, truths[42].box_h);
  EXPECT_EQ(mixed[42].action_w_rad_s, truths[42].action_w_rad_s);

  // Bad input.
  styles.pop_back();
  EXPECT_THROW(flight_truths(sc, track, times, styles), std::invalid_argument);
  styles.push_back(Style::kOrbiting);
  EXPECT_THROW(flight_truths(sc, FlownTrack{}, times, styles), std::invalid_argument);
}

TEST(FlownTrack, SCL_022_HoveringCameraIsNoOrbit) {
  // The drone parked at the start pose: the subject walks away, no sweep around it.
  const ImitationScene sc(spec(4));
  FlownTrack track;
  track.add(0.0, sc.start_pose());
  track.add(20.0, sc.start_pose());
  std::vector<double> times;
  std::vector<Style> styles;
  for (int i = 0; i < 80; ++i) times.push_back(i / 4.0), styles.push_back(Style::kOrbiting);
  const auto truths = flight_truths(sc, track, times, styles);
  EXPECT_FALSE(check_style(truths, Style::kOrbiting, sc.camera()).pass);
  EXPECT_EQ(truths[10].action_v_dir, Vec3::Zero());  // no motion, no direction
}

TEST(FlownTrack, SCL_023_FrameTruthAtMatchesTheClipTruthBitForBit) {
  for (int s = 0; s < 5; ++s) {
    ClipSpec cs;
    cs.style = static_cast<Style>(s);
    cs.seed = 11 + static_cast<std::uint64_t>(s);
    cs.duration_s = 6.0;
    cs.scene.ground_size_px = 256;
    const Clip clip(cs);
    const Trajectory& tr = clip.trajectory();
    for (int i = 0; i < clip.frame_count(); ++i) {
      const double t = clip.frame_time_s(i);
      const FrameTruth a = clip.truth(i);
      const FrameTruth b = frame_truth_at(clip.scene(), clip.subject(), clip.look(), clip.camera(),
                                          [&](double u) { return tr.at(u); }, i, t, tr.style_at(t), tr.segment_at(t));
      EXPECT_EQ(a.camera.position_m, b.camera.position_m);
      EXPECT_EQ(a.camera.yaw_rad, b.camera.yaw_rad);
      EXPECT_EQ(a.box_x, b.box_x);
      EXPECT_EQ(a.box_h, b.box_h);
      EXPECT_EQ(a.visible_fraction, b.visible_fraction);
      EXPECT_EQ(a.orient_sin, b.orient_sin);
      EXPECT_EQ(a.action_w_rad_s, b.action_w_rad_s);
      EXPECT_EQ(a.action_v_dir, b.action_v_dir);
      EXPECT_EQ(a.style, b.style);
      EXPECT_EQ(a.segment, b.segment);
    }
  }
}
