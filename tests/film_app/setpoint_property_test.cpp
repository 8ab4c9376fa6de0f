// FAPP-020..FAPP-022: random, NaN and infinite network outputs through the runtime's real chain
// (sanitize_action -> plan_next_waypoint -> track_waypoint -> SafetySupervisor::step -> the DJI
// conversions): every value that would leave the runtime is finite and inside SafetyLimits{}.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "film/app/film_app.hpp"
#include "film/app/shot_planner.hpp"
#include "film/motion/tracking_controller.hpp"
#include "film/safety/safety_supervisor.hpp"

#ifndef IMITFILM_FAPP_PROPERTY_CASES
#define IMITFILM_FAPP_PROPERTY_CASES 100000
#endif

namespace imitfilm::film::app {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kFInf = std::numeric_limits<float>::infinity();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

class Gen {
 public:
  explicit Gen(std::uint64_t seed) : rng_(seed) {}
  double uni(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  bool chance(double p) { return uni(0.0, 1.0) < p; }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  // One network output component: ordinary values, huge ones, infinities, NaN, denormals, zeros.
  float component() {
    switch (pick(10)) {
      case 0: case 1: case 2: case 3: return static_cast<float>(std::normal_distribution<double>(0, 1)(rng_));
      case 4: return static_cast<float>(uni(-3.0, 3.0));
      case 5: return static_cast<float>((chance(0.5) ? 1 : -1) * std::pow(10.0, uni(3.0, 38.5)));  // up to FLT_MAX
      case 6: return chance(0.5) ? kFInf : -kFInf;
      case 7: return std::numeric_limits<float>::quiet_NaN();
      case 8: return static_cast<float>((chance(0.5) ? 1 : -1) * std::numeric_limits<float>::denorm_min() * uni(1, 1e6));
      default: return chance(0.5) ? 0.0f : -0.0f;
    }
  }
  // Sometimes-broken doubles for the subject centre and timing.
  double wild(double ordinary) {
    switch (pick(40)) {
      case 0: return kNan;
      case 1: return kInf;
      case 2: return -kInf;
      case 3: return (chance(0.5) ? 1 : -1) * 1e200;
      default: return ordinary;
    }
  }

 private:
  std::mt19937_64 rng_;
};

bool fin(double v) { return std::isfinite(v); }

// The planner's inputs as FilmApp sets them: the default configuration (static: FilmConfig is large
// for a test's stack; reset for each test) and a waypoint step of `step_s`.
FilmConfig& default_config() {
  static FilmConfig config;
  config = FilmConfig{};
  return config;
}
PlannerConfig planner_stepping(double step_s) {
  PlannerConfig planner{};
  planner.step_s = step_s;
  return planner;
}

TEST(SetpointProperty, FAPP020_SanitizedActionIsFiniteAndBounded) {
  Gen g(7);
  for (int i = 0; i < 20000; ++i) {
    float raw[7];
    for (float& x : raw) x = g.component();
    const Action a = sanitize_action(raw);
    double vn = 0;
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(fin(a.w[k]) && std::fabs(a.w[k]) <= 3.0) << i;
      ASSERT_TRUE(fin(a.v[k])) << i;
      vn += a.v[k] * a.v[k];
    }
    ASSERT_LE(std::sqrt(vn), 1.0 + 1e-12) << i;
    ASSERT_TRUE(fin(a.s) && a.s >= 0.0 && a.s <= 1.0) << i;
  }
  // Non-finite components are zero motion, finite ones pass (clamped).
  const float raw[7] = {kFInf, std::numeric_limits<float>::quiet_NaN(), 0.5f, 0.0f, 0.0f, 0.25f, 2.0f};
  const Action a = sanitize_action(raw);
  EXPECT_EQ(a.w[0], 0.0);
  EXPECT_EQ(a.w[1], 0.0);
  EXPECT_EQ(a.w[2], 0.5);
  EXPECT_EQ(a.v[2], 0.25);  // shorter than 1: kept (a hovering camera's label)
  EXPECT_EQ(a.s, 1.0);
}

// "A v longer than 1 is normalised" (shot_planner.hpp), also for components far beyond 1e6: an
// earlier sanitize_action clamped each component to 1e6 before dividing by the unclamped norm, so
// such a direction came out far shorter than 1.
TEST(SetpointProperty, FAPP020_LongDirectionIsNormalisedToUnitLength) {
  for (float big : {2.0f, 1e3f, 1e7f, 1e20f}) {
    const float raw[7] = {0, 0, 0, big, -big, 0, 0.5f};
    const Action a = sanitize_action(raw);
    EXPECT_NEAR(std::sqrt(a.v[0] * a.v[0] + a.v[1] * a.v[1] + a.v[2] * a.v[2]), 1.0, 1e-9) << big;
    EXPECT_NEAR(a.v[0], -a.v[1], 1e-12) << big;
  }
}

// Whatever the action and the predicted subject centre (NaN, infinite, huge), a finite pose gives a
// finite waypoint with the gimbal pitch inside the planner's range, due when the planner says.
TEST(SetpointProperty, FAPP021_WaypointIsFiniteForAnyActionAndSubjectCentre) {
  const PlannerConfig planner = planner_stepping(0.5);
  FilmConfig& config = default_config();
  Gen g(21);
  for (int i = 0; i < 20000; ++i) {
    float raw[7];
    for (float& x : raw) x = g.component();
    const Action act = sanitize_action(raw);
    config.framing_gain = g.uni(0.0, 1.0);
    const CameraPose pose{Vec3{g.uni(-130, 130), g.uni(-130, 130), g.uni(-5, 80)}, g.uni(-kPi, kPi),
                          g.uni(planner.min_gimbal_pitch_rad, planner.max_gimbal_pitch_rad)};
    const Vec3 q{g.wild(pose.position_m.x + g.uni(-40, 40)), g.wild(pose.position_m.y + g.uni(-40, 40)),
                 g.wild(g.uni(0.0, 2.0))};
    const bool with_action = g.chance(0.9);
    PlanRules rules;  // every combination of the per-style rules (FAPP-036..039)
    rules.framing_assist = g.chance(0.7);
    rules.keep_distance = g.chance(0.7);
    rules.keep_viewpoint = g.chance(0.5);
    rules.viewpoint_gain = g.chance(0.8) ? g.uni(0.0, 1.0) : g.wild(g.uni(-2.0, 3.0));
    rules.aim_at_subject = g.chance(0.3);
    rules.pass_over = g.chance(0.3);
    rules.retreat_only = g.chance(0.3);
    rules.hold_line = g.chance(0.5);
    rules.hold_orbit = g.chance(0.5);
    rules.reacquire = g.chance(0.7);
    rules.pace_m_s = g.chance(0.5) ? g.wild(g.uni(-2.0, 12.0)) : 0.0;
    rules.approach_gain = g.chance(0.5) ? g.wild(g.uni(-0.5, 1.5)) : 0.0;
    rules.tight_framing = g.chance(0.5);
    const Vec3 subject_velocity{g.wild(g.uni(-3, 3)), g.wild(g.uni(-3, 3)), g.wild(g.uni(-1, 1))};
    const bool seen = g.chance(0.8);
    const Viewpoint vp{g.wild(g.uni(-10, 10)), g.wild(g.uni(-kPi, kPi))};
    HeldLine line;  // unset, or held along a random horizontal direction, with wild aiming inputs
    if (g.chance(0.5)) {
      const double b = g.uni(-kPi, kPi), b0 = b + g.uni(-0.5, 0.5);
      line.set = true;
      line.direction = Vec3{std::cos(b), std::sin(b), 0.0};
      line.first_direction = Vec3{std::cos(b0), std::sin(b0), 0.0};
      line.miss_m = g.wild(g.uni(-15.0, 15.0));
    }
    line.pass_in_s = g.chance(0.7) ? g.wild(g.uni(-5.0, 15.0)) : 0.0;
    line.subject_velocity_m_s = Vec3{g.wild(g.uni(-3, 3)), g.wild(g.uni(-3, 3)), g.wild(g.uni(-1, 1))};
    HeldOrbit orbit;  // unset, or a random circle (radius, height, rate: sometimes wild)
    if (g.chance(0.5)) {
      orbit.set = true;
      orbit.radius_m = g.wild(g.uni(0.0, 120.0));
      orbit.height_m = g.wild(g.uni(-5.0, 80.0));
      orbit.sense = g.chance(0.5) ? 1.0 : -1.0;
      orbit.rate_rad_s = g.wild(g.uni(-1.0, 2.0));
    }
    orbit.segment_s = g.chance(0.7) ? g.wild(g.uni(-5.0, 40.0)) : 0.0;
    const bool was_set = orbit.set;
    const Waypoint wp = plan_next_waypoint(config, planner, pose, q, with_action ? &act : nullptr, rules,
                                           g.chance(0.8) ? &vp : nullptr, g.chance(0.8) ? &line : nullptr, seen,
                                           g.chance(0.8) ? &orbit : nullptr,
                                           g.chance(0.8) ? &subject_velocity : nullptr);
    ASSERT_TRUE(!line.set || (finite(line.direction) && std::fabs(norm(line.direction) - 1.0) < 1e-9)) << "case " << i;
    // A circle fixed here has a finite radius within its limits, a finite height and rate.
    ASSERT_TRUE(was_set || !orbit.set ||
                (orbit.radius_m >= kOrbitMinRadius_m && orbit.radius_m <= kOrbitMaxRadius_m && fin(orbit.height_m) &&
                 fin(orbit.rate_rad_s) && orbit.rate_rad_s > 0.0 && std::fabs(orbit.sense) == 1.0))
        << "case " << i;
    ASSERT_TRUE(finite(wp.position_m) && fin(wp.yaw_rad) && fin(wp.gimbal_pitch_rad)) << "case " << i;
    ASSERT_LE(std::fabs(wp.yaw_rad), kPi + 1e-12) << "case " << i;
    ASSERT_GE(wp.gimbal_pitch_rad, planner.min_gimbal_pitch_rad) << "case " << i;
    ASSERT_LE(wp.gimbal_pitch_rad, planner.max_gimbal_pitch_rad) << "case " << i;
    ASSERT_EQ(wp.due_in_s, planner.step_s) << "case " << i;
    // One step never asks for more than the planner's speed allows (8 m/s x 0.5 s), and before the
    // first action (or while a lost subject is looked for) the drone holds its position.
    const Vec3 d = wp.position_m - pose.position_m;
    ASSERT_LE(norm(d), planner.max_speed_m_s * planner.step_s + 1e-9) << "case " << i;
    if (!with_action || (!seen && rules.reacquire)) {
      ASSERT_EQ(norm(d), 0.0) << "case " << i;
    }
  }
}

// A fly-through segment flies without the framing assist: with the subject 60 degrees off the
// camera's heading and 20 degrees below the gimbal's line, the assisted waypoint turns towards it and
// the unassisted one keeps exactly the network's yaw and pitch rates; before the first action both
// frame the subject (the operator's start).
TEST(SetpointProperty, FAPP036_FlyThroughSegmentsFlyWithoutTheFramingAssist) {
  const PlannerConfig planner = planner_stepping(0.25);
  FilmConfig& config = default_config();
  config.framing_gain = 0.5;
  const CameraPose pose{Vec3{0.0, 0.0, 5.0}, 0.0, -0.2};
  const Vec3 q{10.0 * std::cos(kPi / 3), 10.0 * std::sin(kPi / 3), 1.0};
  const float raw[7] = {0.0f, 0.0f, 0.1f, 1.0f, 0.0f, 0.0f, 0.1f};  // yaw rate 0.1 rad/s, forward
  const Action act = sanitize_action(raw);
  const PlanRules fly_through = plan_rules_for(Style::kFlyThrough);
  ASSERT_FALSE(fly_through.framing_assist);
  const Waypoint plain = plan_next_waypoint(config, planner, pose, q, &act, fly_through);
  EXPECT_NEAR(plain.yaw_rad, 0.1 * planner.step_s, 1e-7);  // w came in as a float
  EXPECT_DOUBLE_EQ(plain.gimbal_pitch_rad, -0.2);
  PlanRules assist_only = fly_through;
  assist_only.framing_assist = true;
  const Waypoint assisted = plan_next_waypoint(config, planner, pose, q, &act, assist_only);
  EXPECT_GT(assisted.yaw_rad, plain.yaw_rad + 0.1);
  EXPECT_EQ(assisted.position_m.x, plain.position_m.x);  // the assist turns the camera, it does not move it
  const Waypoint start_off = plan_next_waypoint(config, planner, pose, q, nullptr, fly_through);
  const Waypoint start_on = plan_next_waypoint(config, planner, pose, q, nullptr, PlanRules{});
  EXPECT_EQ(start_off.yaw_rad, start_on.yaw_rad);
  EXPECT_GT(start_off.yaw_rad, 0.5);
}

// A fly-through segment flies the ray search of DESIGN.md section 7 alone: subject 10 m straight
// ahead, the network asks for a small subject (a distance far beyond it) and forward travel. The ray's
// nearest point at that distance lies past the subject, so the fly-through waypoint goes the whole
// step forward, towards and on over the subject; distance keeping (every other style) pulls it back
// towards the near-side distance instead, and the framing rules are those of FAPP-036.
TEST(SetpointProperty, FAPP037_FlyThroughSegmentsFlyOnAlongTheRayWithoutDistanceKeeping) {
  const PlannerConfig planner = planner_stepping(0.25);
  FilmConfig& config = default_config();
  const CameraPose pose{Vec3{0.0, 0.0, 5.0}, 0.0, -0.2};
  const Vec3 q{10.0, 0.0, 1.0};
  const float raw[7] = {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.03f};  // forward, subject 3 % of the image
  const Action act = sanitize_action(raw);
  const PlanRules fly_through = plan_rules_for(Style::kFlyThrough);
  EXPECT_FALSE(fly_through.keep_distance);
  const Waypoint flown = plan_next_waypoint(config, planner, pose, q, &act, fly_through);
  EXPECT_GT(flown.target_distance_m, 20.0);
  EXPECT_DOUBLE_EQ(flown.position_m.x, planner.max_speed_m_s * planner.step_s);  // the whole step, along v
  EXPECT_DOUBLE_EQ(flown.position_m.y, 0.0);
  EXPECT_DOUBLE_EQ(flown.position_m.z, 5.0);
  for (Style other : {Style::kFollow, Style::kSuperDolly}) {
    const PlanRules rules = plan_rules_for(other);
    EXPECT_TRUE(rules.keep_distance && rules.framing_assist) << to_string(other);
    const Waypoint kept = plan_next_waypoint(config, planner, pose, q, &act, rules);
    EXPECT_LT(kept.position_m.x, flown.position_m.x - 1.0) << to_string(other);
  }
  // An orbit holds its circle instead (FAPP-048): its first step fixes the radius short of the subject.
  const PlanRules orbit = plan_rules_for(Style::kOrbiting);
  EXPECT_TRUE(orbit.hold_orbit && !orbit.keep_distance && orbit.framing_assist);
  HeldOrbit circle;
  const Waypoint round = plan_next_waypoint(config, planner, pose, q, &act, orbit, nullptr, nullptr, true, &circle);
  ASSERT_TRUE(circle.set);
  EXPECT_LT(round.position_m.x, flown.position_m.x - 1.0);
}

// A fly-by is a straight line past the subject: no distance keeping (it bent the line into an arc
// round the subject), the ray search alone, but framed like every style that turns to the subject.
TEST(SetpointProperty, FAPP038_FlyBySegmentsFlyTheRayWithoutDistanceKeepingButFramed) {
  const PlannerConfig planner = planner_stepping(0.25);
  FilmConfig& config = default_config();
  const CameraPose pose{Vec3{0.0, 0.0, 5.0}, 0.0, -0.2};
  const Vec3 q{10.0, 6.0, 1.0};  // ahead and to the left, outside the dead band
  const float raw[7] = {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.03f};  // forward, a distance the ray never reaches
  const Action act = sanitize_action(raw);
  const PlanRules fly_by = plan_rules_for(Style::kFlyBy);
  EXPECT_FALSE(fly_by.keep_distance);
  EXPECT_TRUE(fly_by.framing_assist);
  EXPECT_FALSE(fly_by.keep_viewpoint);
  const Waypoint wp = plan_next_waypoint(config, planner, pose, q, &act, fly_by);
  EXPECT_DOUBLE_EQ(wp.position_m.y, 0.0);  // on the ray along v: the line stays straight
  EXPECT_DOUBLE_EQ(wp.position_m.z, 5.0);
  EXPECT_GT(wp.position_m.x, 0.0);
  EXPECT_GT(wp.yaw_rad, 0.0);  // turned towards the subject on the left
  PlanRules with_distance = fly_by;
  with_distance.keep_distance = true;
  const Waypoint bent = plan_next_waypoint(config, planner, pose, q, &act, with_distance);
  EXPECT_GT(std::fabs(bent.position_m.y), 0.1);  // what the rule removed: the step off the line
}

// A fly-by holds its line: the first moving step fixes the horizontal direction, and when the
// camera has turned (the heading-frame v turns with it) the next steps stay on that line, a full
// step forwards (the ray search's height within the step), whatever v says along it. No other style
// holds a line.
TEST(SetpointProperty, FAPP042_FlyByHoldsTheLineOfItsFirstStep) {
  const PlannerConfig planner = planner_stepping(0.25);
  FilmConfig& config = default_config();
  const Vec3 q{20.0, 3.0, 1.0};  // ahead, 3 m off the line: within kFlyByMaxMissRatio, nothing to turn
  const float raw[7] = {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.03f};  // forward, a distance the ray never reaches
  const Action act = sanitize_action(raw);
  const PlanRules fly_by = plan_rules_for(Style::kFlyBy);
  ASSERT_TRUE(fly_by.hold_line);
  HeldLine line;
  const CameraPose start{Vec3{0.0, 0.0, 5.0}, 0.0, -0.2};
  plan_next_waypoint(config, planner, start, q, &act, fly_by, nullptr, &line);
  ASSERT_TRUE(line.set);
  EXPECT_NEAR(line.direction.x, 1.0, 1e-12);
  EXPECT_NEAR(line.direction.y, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(line.miss_m, kFlyByMinMiss_m);  // 3 m on the left, widened to the least miss
  // 30 degrees later the camera looks right; the same forward v would leave the line.
  const CameraPose turned{Vec3{1.0, 0.0, 5.0}, -0.5236, -0.2};
  const Waypoint free_wp = plan_next_waypoint(config, planner, turned, q, &act, fly_by);
  const Waypoint held = plan_next_waypoint(config, planner, turned, q, &act, fly_by, nullptr, &line);
  const double step = kFlyByPace * planner.step_s;
  EXPECT_LT(free_wp.position_m.y, -0.1);
  EXPECT_DOUBLE_EQ(held.position_m.y, 0.0);
  EXPECT_DOUBLE_EQ(held.position_m.z, free_wp.position_m.z);
  EXPECT_NEAR(norm(held.position_m - turned.position_m), step, 1e-12);  // the whole step, on the line
  EXPECT_GT(held.position_m.x - 1.0, 0.9 * step);
  // The framing assist aims from where the held waypoint is: turned towards the subject's bearing
  // from there (outside the dead band), by part of the error.
  const double bearing = std::atan2(q.y - held.position_m.y, q.x - held.position_m.x);
  ASSERT_GT(bearing - turned.yaw_rad, config.framing_dead_band_rad);
  EXPECT_GT(held.yaw_rad, turned.yaw_rad);
  EXPECT_LT(held.yaw_rad, bearing);
  // A v that points back along the line: the fly-by flies on (flights that stopped were read as orbits).
  const float back[7] = {0.0f, 0.0f, 0.0f, -1.0f, 0.0f, 0.0f, 0.03f};
  const Action reverse = sanitize_action(back);
  const Waypoint on = plan_next_waypoint(config, planner, start, q, &reverse, fly_by, nullptr, &line);
  EXPECT_GT(on.position_m.x, 0.9 * step);
  EXPECT_DOUBLE_EQ(on.position_m.y, 0.0);
  for (Style other : {Style::kFlyThrough, Style::kFollow, Style::kOrbiting, Style::kSuperDolly}) {
    EXPECT_FALSE(plan_rules_for(other).hold_line) << to_string(other);
  }
}

// The held line is aimed where the pass will be: at the subject's predicted place at the pass,
// missing it by at most kFlyByMaxMissRatio of the distance and at least kFlyByMinMiss_m on the side
// the network chose; re-aimed until kFlyByReaimUntilS before the pass, within kFlyByMaxReaimRad of
// its first direction; paced to reach the pass point at the pass time.
TEST(SetpointProperty, FAPP047_AFlyByLineIsAimedAndPacedForItsPass) {
  const PlannerConfig planner = planner_stepping(0.25);
  FilmConfig& config = default_config();
  const PlanRules fly_by = plan_rules_for(Style::kFlyBy);
  const CameraPose start{Vec3{0.0, 0.0, 5.0}, 0.0, -0.2};
  const float raw[7] = {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.03f};  // straight along x
  const Action act = sanitize_action(raw);
  auto left_miss = [](const HeldLine& l, Vec3 r) { return -l.direction.y * r.x + l.direction.x * r.y; };

  // A subject 20 m ahead walking +y at 1 m/s, the pass 10 s away: it will be at (20, 10), which
  // the network's line would miss by 10 m (0.45 of the distance). The line turns left to miss it by
  // 0.2 of the 22.4 m, still on the left.
  HeldLine walking;
  walking.pass_in_s = 10.0;
  walking.subject_velocity_m_s = Vec3{0.0, 1.0, 0.0};
  const Vec3 q{20.0, 0.0, 1.0};
  plan_next_waypoint(config, planner, start, q, &act, fly_by, nullptr, &walking);
  ASSERT_TRUE(walking.set);
  const Vec3 at_pass{20.0, 10.0, 0.0};
  EXPECT_NEAR(std::fabs(norm(walking.direction) - 1.0), 0.0, 1e-12);
  EXPECT_NEAR(left_miss(walking, at_pass), kFlyByMaxMissRatio * norm(at_pass), 1e-9);
  EXPECT_NEAR(walking.miss_m, kFlyByMaxMissRatio * norm(at_pass), 1e-9);
  EXPECT_GT(walking.direction.y, 0.2);
  EXPECT_DOUBLE_EQ(walking.first_direction.x, walking.direction.x);

  // Without a velocity the same subject is 0 m off the line: the line stays, with the least miss.
  HeldLine still;
  still.pass_in_s = 10.0;
  plan_next_waypoint(config, planner, start, q, &act, fly_by, nullptr, &still);
  EXPECT_NEAR(still.direction.x, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(still.miss_m, kFlyByMinMiss_m);

  // A subject behind the network's line (a v away from it): the line turns to pass it ahead.
  HeldLine behind;
  plan_next_waypoint(config, planner, start, Vec3{-15.0, 2.0, 1.0}, &act, fly_by, nullptr, &behind);
  EXPECT_LT(behind.direction.x, -0.9);
  EXPECT_GT(dot(Vec3{-15.0, 2.0, 0.0}, behind.direction), 0.0);

  // Re-aiming: the subject now walks fast to the side; while the pass is more than
  // kFlyByReaimUntilS away the line turns after it, but by at most kFlyByMaxReaimRad.
  HeldLine reaimed = still;
  reaimed.pass_in_s = 8.0;
  reaimed.subject_velocity_m_s = Vec3{0.0, 3.0, 0.0};
  plan_next_waypoint(config, planner, start, q, &act, fly_by, nullptr, &reaimed);
  EXPECT_NEAR(std::atan2(reaimed.direction.y, reaimed.direction.x), kFlyByMaxReaimRad, 1e-9);
  HeldLine late = still;
  late.pass_in_s = kFlyByReaimUntilS;
  late.subject_velocity_m_s = Vec3{0.0, 3.0, 0.0};
  plan_next_waypoint(config, planner, start, q, &act, fly_by, nullptr, &late);
  EXPECT_DOUBLE_EQ(late.direction.x, still.direction.x);
  EXPECT_DOUBLE_EQ(late.direction.y, still.direction.y);

  // Pace: 20 m to the pass point in 10 s is 2 m/s; in 100 s the least pace; once the pass is due,
  // or its point is behind, the fly-by's pace.
  auto step_for = [&](double pass_in_s, Vec3 subject) {
    HeldLine l = still;
    l.pass_in_s = pass_in_s;
    return norm(plan_next_waypoint(config, planner, start, subject, &act, fly_by, nullptr, &l).position_m -
                start.position_m) / planner.step_s;
  };
  EXPECT_NEAR(step_for(10.0, q), 2.0, 1e-9);
  EXPECT_NEAR(step_for(100.0, q), kFlyByMinPace, 1e-9);
  EXPECT_NEAR(step_for(0.0, q), kFlyByPace, 1e-9);
  EXPECT_NEAR(step_for(10.0, Vec3{-20.0, 0.0, 1.0}), kFlyByPace, 1e-9);
}

// A fly-by's step is limited to kFlyByPace; the other styles keep the planner's speed limit.
TEST(SetpointProperty, FAPP043_FlyByFliesAtItsPace) {
  const PlannerConfig planner = planner_stepping(0.25);
  FilmConfig& config = default_config();
  const CameraPose pose{Vec3{0.0, 0.0, 5.0}, 0.0, -0.2};
  const Vec3 q{40.0, 8.0, 1.0};
  const float raw[7] = {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.5f};  // forward, the subject wanted large
  const Action act = sanitize_action(raw);
  const PlanRules fly_by = plan_rules_for(Style::kFlyBy);
  EXPECT_DOUBLE_EQ(fly_by.pace_m_s, kFlyByPace);
  const Waypoint paced = plan_next_waypoint(config, planner, pose, q, &act, fly_by);
  EXPECT_NEAR(paced.position_m.x, kFlyByPace * planner.step_s, 1e-12);
  PlanRules unpaced = fly_by;
  unpaced.pace_m_s = 0.0;
  const Waypoint fast = plan_next_waypoint(config, planner, pose, q, &act, unpaced);
  EXPECT_NEAR(fast.position_m.x, planner.max_speed_m_s * planner.step_s, 1e-12);
  unpaced.pace_m_s = 20.0;  // above the planner's limit: the limit holds
  EXPECT_NEAR(plan_next_waypoint(config, planner, pose, q, &act, unpaced).position_m.x,
              planner.max_speed_m_s * planner.step_s, 1e-12);
  for (Style other : {Style::kFlyThrough, Style::kFollow, Style::kOrbiting, Style::kSuperDolly}) {
    EXPECT_DOUBLE_EQ(plan_rules_for(other).pace_m_s, 0.0) << to_string(other);
  }
}

// A subject not seen this frame: the waypoint holds the position and turns the camera fully to the
// predicted subject (as before the first action), in every style but a fly-through, which flies on
// along its line without turning.
TEST(SetpointProperty, FAPP044_ALostSubjectIsLookedForInPlaceExceptInAFlyThrough) {
  const PlannerConfig planner = planner_stepping(0.25);
  FilmConfig& config = default_config();
  const CameraPose pose{Vec3{0.0, 0.0, 5.0}, 0.0, -0.2};
  const Vec3 behind_left{-6.0, 6.0, 0.9};  // 135 degrees off the camera's heading
  const float raw[7] = {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.1f};
  const Action act = sanitize_action(raw);
  for (Style style : {Style::kFlyBy, Style::kFollow, Style::kOrbiting, Style::kSuperDolly}) {
    const PlanRules rules = plan_rules_for(style);
    EXPECT_TRUE(rules.reacquire) << to_string(style);
    HeldLine line;
    const Waypoint lost = plan_next_waypoint(config, planner, pose, behind_left, &act, rules, nullptr, &line, false);
    const Waypoint start = plan_next_waypoint(config, planner, pose, behind_left, nullptr, rules);
    EXPECT_EQ(norm(lost.position_m - pose.position_m), 0.0) << to_string(style);
    EXPECT_FALSE(line.set) << to_string(style) << ": a held position fixes no line";
    EXPECT_DOUBLE_EQ(lost.yaw_rad, start.yaw_rad) << to_string(style);
    EXPECT_GT(lost.yaw_rad, 2.0) << to_string(style);  // turned most of the way to 135 degrees
    const Waypoint seen = plan_next_waypoint(config, planner, pose, behind_left, &act, rules, nullptr, nullptr, true);
    EXPECT_GT(norm(seen.position_m - pose.position_m), 0.0) << to_string(style);
  }
  const PlanRules fly_through = plan_rules_for(Style::kFlyThrough);
  EXPECT_FALSE(fly_through.reacquire);
  const Waypoint on = plan_next_waypoint(config, planner, pose, behind_left, &act, fly_through, nullptr, nullptr, false);
  EXPECT_GT(on.position_m.x, 0.0);
  EXPECT_DOUBLE_EQ(on.yaw_rad, 0.0);
}

// A super-dolly only retreats: a step towards the subject (along the camera's horizontal axis) loses
// its forward part and keeps its sideways and vertical parts; a backward step is untouched. No other
// style has the rule.
TEST(SetpointProperty, FAPP046_ASuperDollyNeverStepsForwards) {
  const PlannerConfig planner{};
  FilmConfig& config = default_config();
  const CameraPose pose{Vec3{0.0, 0.0, 5.0}, 0.0, -0.2};  // looking east
  const Vec3 q{8.0, 0.0, 0.9};
  const PlanRules dolly = plan_rules_for(Style::kSuperDolly);
  ASSERT_TRUE(dolly.retreat_only);
  PlanRules plain = dolly;
  plain.retreat_only = false;
  plain.keep_distance = false;
  plain.keep_viewpoint = false;
  PlanRules retreating = plain;
  retreating.retreat_only = true;
  const float ahead_left[7] = {0.0f, 0.0f, 0.0f, 0.8f, 0.6f, 0.0f, 0.1f};  // forward and left
  const Action towards = sanitize_action(ahead_left);
  const Waypoint free_wp = plan_next_waypoint(config, planner, pose, q, &towards, plain);
  const Waypoint held = plan_next_waypoint(config, planner, pose, q, &towards, retreating);
  ASSERT_GT(free_wp.position_m.x, 0.1);
  EXPECT_NEAR(held.position_m.x, 0.0, 1e-12);
  EXPECT_TRUE(held.moved);  // sideways: still a move
  const float straight[7] = {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.1f};  // straight at the subject
  const Action at = sanitize_action(straight);
  const Waypoint stopped = plan_next_waypoint(config, planner, pose, q, &at, retreating);
  EXPECT_NEAR(stopped.position_m.x, 0.0, 1e-12);
  EXPECT_FALSE(stopped.moved);
  EXPECT_DOUBLE_EQ(held.position_m.y, free_wp.position_m.y);
  EXPECT_DOUBLE_EQ(held.position_m.z, free_wp.position_m.z);
  const float back_right[7] = {0.0f, 0.0f, 0.0f, -0.8f, -0.6f, 0.0f, 0.05f};  // far: the ray goes back
  const Action away = sanitize_action(back_right);
  const Waypoint back_free = plan_next_waypoint(config, planner, pose, q, &away, plain);
  const Waypoint back_held = plan_next_waypoint(config, planner, pose, q, &away, retreating);
  ASSERT_LT(back_free.position_m.x, -0.1);
  EXPECT_DOUBLE_EQ(back_held.position_m.x, back_free.position_m.x);
  EXPECT_DOUBLE_EQ(back_held.position_m.y, back_free.position_m.y);
  for (Style other : {Style::kFlyBy, Style::kFlyThrough, Style::kFollow, Style::kOrbiting}) {
    EXPECT_FALSE(plan_rules_for(other).retreat_only) << to_string(other);
  }
}

// A fly-through with segments after it looks for a subject lost kLookBackAfterS, so that the shot
// lives on to fly them; the last segment, and a subject lost for less, keep the fly-through's rules.
TEST(SetpointProperty, FAPP045_AFlyThroughWithSegmentsAfterItLooksBackForALostSubject) {
  const PlanRules fly_through = plan_rules_for(Style::kFlyThrough);
  ASSERT_FALSE(fly_through.reacquire);
  EXPECT_FALSE(look_back_if_more_to_fly(fly_through, true, kLookBackAfterS - 0.25).reacquire);
  EXPECT_TRUE(look_back_if_more_to_fly(fly_through, true, kLookBackAfterS).reacquire);
  EXPECT_FALSE(look_back_if_more_to_fly(fly_through, false, 10.0).reacquire);
  // Nothing else changes, and a style that reacquires anyway keeps doing so.
  const PlanRules looking = look_back_if_more_to_fly(fly_through, true, 4.0);
  EXPECT_EQ(looking.framing_assist, fly_through.framing_assist);
  EXPECT_EQ(looking.aim_at_subject, fly_through.aim_at_subject);
  EXPECT_EQ(looking.pass_over, fly_through.pass_over);
  EXPECT_TRUE(look_back_if_more_to_fly(plan_rules_for(Style::kFollow), false, 0.0).reacquire);
  // Looking back means what reacquire means: hold and turn to the predicted subject.
  const PlannerConfig planner{};
  FilmConfig& config = default_config();
  const CameraPose pose{Vec3{0.0, 0.0, 5.0}, 0.0, -0.2};
  const Vec3 behind{-8.0, 1.0, 0.9};
  const float raw[7] = {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.1f};
  const Action act = sanitize_action(raw);
  const Waypoint wp = plan_next_waypoint(config, planner, pose, behind, &act, looking, nullptr, nullptr, false);
  EXPECT_EQ(norm(wp.position_m - pose.position_m), 0.0);
  EXPECT_GT(std::fabs(wp.yaw_rad), 2.0);
}

// Follow and super-dolly keep the demo's viewpoint on the subject: the waypoint turns about the
// subject towards bearing = heading - phi, at its distance; the other styles and a missing
// viewpoint leave it where the ray search put it.
TEST(SetpointProperty, FAPP039_FollowAndSuperDollyTurnTowardsTheDemosViewpoint) {
  const PlannerConfig planner = planner_stepping(0.5);
  FilmConfig& config = default_config();
  const CameraPose pose{Vec3{0.0, -8.0, 4.0}, kPi / 2, -0.2};  // south of the subject, looking north
  const Vec3 q{0.0, 0.0, 0.9};
  const float raw[7] = {0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f};  // no motion of its own
  const Action act = sanitize_action(raw);
  // The subject walks east; a follow demo sees it from behind (phi = pi: camera to the west).
  const Viewpoint behind{0.0, kPi};
  for (Style style : {Style::kFollow, Style::kSuperDolly}) {
    PlanRules rules = plan_rules_for(style);
    EXPECT_TRUE(rules.keep_viewpoint) << to_string(style);
    rules.keep_distance = false;  // the viewpoint rule alone
    rules.retreat_only = false;
    const Waypoint wp = plan_next_waypoint(config, planner, pose, q, &act, rules, &behind);
    const double before = std::atan2(pose.position_m.y - q.y, pose.position_m.x - q.x);  // -pi/2
    const double after = std::atan2(wp.position_m.y - q.y, wp.position_m.x - q.x);
    EXPECT_LT(after, before - 0.1) << to_string(style);  // turned towards the west (-pi), clockwise seen from above
    // A turn longer than the step limit goes as far along the chord as the limit allows.
    EXPECT_LE(std::hypot(wp.position_m.x - q.x, wp.position_m.y - q.y), 8.0 + 1e-9) << to_string(style);
    EXPECT_DOUBLE_EQ(wp.position_m.z, 4.0);
    EXPECT_LE(norm(wp.position_m - pose.position_m), planner.max_speed_m_s * planner.step_s + 1e-9);
    const Waypoint none = plan_next_waypoint(config, planner, pose, q, &act, rules, nullptr);
    EXPECT_DOUBLE_EQ(none.position_m.x, pose.position_m.x) << to_string(style);
    // Within the step limit, the turn is the style's gain of the angle: 0.3 rad to go here.
    const Viewpoint near_behind{0.0, kPi / 2 + 0.3};
    const Waypoint small = plan_next_waypoint(config, planner, pose, q, &act, rules, &near_behind);
    const double turned_to = std::atan2(small.position_m.y - q.y, small.position_m.x - q.x);
    EXPECT_NEAR(turned_to, before - rules.viewpoint_gain * 0.3, 1e-9) << to_string(style);
    EXPECT_NEAR(std::hypot(small.position_m.x - q.x, small.position_m.y - q.y), 8.0, 1e-9) << to_string(style);
    rules.viewpoint_gain = std::numeric_limits<double>::quiet_NaN();  // not a gain: no turn
    EXPECT_DOUBLE_EQ(plan_next_waypoint(config, planner, pose, q, &act, rules, &near_behind).position_m.x,
                     pose.position_m.x) << to_string(style);
  }
  EXPECT_DOUBLE_EQ(plan_rules_for(Style::kFollow).viewpoint_gain, kViewpointGain);
  EXPECT_DOUBLE_EQ(plan_rules_for(Style::kSuperDolly).viewpoint_gain, kSuperDollyViewpointGain);
  for (Style style : {Style::kFlyBy, Style::kFlyThrough, Style::kOrbiting}) {
    PlanRules rules = plan_rules_for(style);
    EXPECT_FALSE(rules.keep_viewpoint) << to_string(style);
    rules.keep_distance = false;
    const Waypoint wp = plan_next_waypoint(config, planner, pose, q, &act, rules, &behind);
    EXPECT_DOUBLE_EQ(wp.position_m.x, pose.position_m.x) << to_string(style);
  }
}

// A follow approaches its distance gently (approach_gain): the waypoint's horizontal distance from
// the predicted subject is the drone's distance from where the subject is now plus the rule's share
// of the way to the ray search's distance, on the ray search's bearing and height. With the subject
// walking away, the drone's distance is measured from its place now, so a drone at the right
// distance keeps pace; an unknown velocity counts as standing still; a gain outside (0, 1) and the
// other styles leave the ray search's waypoint.
TEST(SetpointProperty, FAPP049_AFollowApproachesItsDistanceGently) {
  const PlannerConfig planner = planner_stepping(0.5);
  FilmConfig& config = default_config();
  const CameraPose pose{Vec3{0.0, -11.0, 4.0}, kPi / 2, -0.3};  // south of the subject, looking north
  const Vec3 q{0.5, 0.0, 0.9};                                   // predicted centre at the due time
  const float raw[7] = {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.2f};  // forward, subject 0.2 tall (~6.8 m)
  const Action act = sanitize_action(raw);
  const auto h = [&](Vec3 p, Vec3 c) { return std::hypot(p.x - c.x, p.y - c.y); };
  PlanRules rules = plan_rules_for(Style::kFollow);
  ASSERT_DOUBLE_EQ(rules.approach_gain, kFollowApproachGain);
  PlanRules ray_rules = rules;
  ray_rules.approach_gain = 0.0;
  const Waypoint ray = plan_next_waypoint(config, planner, pose, q, &act, ray_rules);
  ASSERT_TRUE(ray.moved);
  ASSERT_LT(h(ray.position_m, q), h(pose.position_m, q) - 1.0);  // the ray search closes in by metres
  const double ray_bearing = std::atan2(ray.position_m.y - q.y, ray.position_m.x - q.x);
  const Vec3 walking{0.0, 1.5, 0.0};  // north, away from the drone
  const Vec3 nan3{std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0};
  struct Case {
    const Vec3* velocity;
    Vec3 now;  // where the subject is now
  } cases[] = {{nullptr, q}, {&nan3, q}, {&walking, q - planner.step_s * walking}};
  for (const Case& c : cases) {
    const Waypoint wp = plan_next_waypoint(config, planner, pose, q, &act, rules, nullptr, nullptr, true, nullptr,
                                           c.velocity);
    const double h_now = h(pose.position_m, c.now);
    EXPECT_NEAR(h(wp.position_m, q), h_now + kFollowApproachGain * (h(ray.position_m, q) - h_now), 1e-9);
    EXPECT_NEAR(std::atan2(wp.position_m.y - q.y, wp.position_m.x - q.x), ray_bearing, 1e-9);
    EXPECT_DOUBLE_EQ(wp.position_m.z, ray.position_m.z);
    EXPECT_DOUBLE_EQ(wp.yaw_rad, ray.yaw_rad);  // the camera is still framed towards the subject
    EXPECT_LE(norm(wp.position_m - pose.position_m), planner.max_speed_m_s * planner.step_s + 1e-9);
  }
  // A drone at about the ray search's distance from where the walking subject is now keeps pace: it
  // moves at least the subject's step (measured from the predicted centre instead, it would lag).
  const Vec3 now = q - planner.step_s * walking;
  const CameraPose at_distance{Vec3{0.0, now.y - h(ray.position_m, q), 4.0}, kPi / 2, -0.3};
  const Waypoint ray2 = plan_next_waypoint(config, planner, at_distance, q, &act, ray_rules);
  const Waypoint kept = plan_next_waypoint(config, planner, at_distance, q, &act, rules, nullptr, nullptr, true,
                                           nullptr, &walking);
  const double h_now2 = h(at_distance.position_m, now);
  EXPECT_NEAR(h(kept.position_m, q), h_now2 + kFollowApproachGain * (h(ray2.position_m, q) - h_now2), 1e-9);
  EXPECT_GE(kept.position_m.y - at_distance.position_m.y, planner.step_s * walking.y);
  // Not a share of the way: the ray search's waypoint, as in every other style.
  for (double g : {0.0, 1.0, -0.5, 2.0, std::numeric_limits<double>::quiet_NaN()}) {
    PlanRules odd = rules;
    odd.approach_gain = g;
    const Waypoint wp = plan_next_waypoint(config, planner, pose, q, &act, odd, nullptr, nullptr, true, nullptr, &walking);
    EXPECT_DOUBLE_EQ(wp.position_m.x, ray.position_m.x) << g;
    EXPECT_DOUBLE_EQ(wp.position_m.y, ray.position_m.y) << g;
  }
  for (Style style : {Style::kFlyBy, Style::kFlyThrough, Style::kOrbiting, Style::kSuperDolly})
    EXPECT_DOUBLE_EQ(plan_rules_for(style).approach_gain, 0.0) << to_string(style);
}

// A follow frames tighter (tight_framing): kTightFramingGain of the subject's bearing error beyond
// kTightFramingDeadBandRad, against the config's gain beyond its dead band in the other styles;
// before the first action both turn all the way beyond the dead band.
TEST(SetpointProperty, FAPP050_AFollowFramesTighter) {
  const PlannerConfig planner = planner_stepping(0.5);
  FilmConfig& config = default_config();
  config.framing_gain = 0.5;
  config.framing_dead_band_rad = 0.10;
  const CameraPose pose{Vec3{0.0, 0.0, 1.8}, 0.0, 0.0};
  const double off = 0.4;  // the subject 0.4 rad to the left, at the camera's height
  const Vec3 q{10.0 * std::cos(off), 10.0 * std::sin(off), 1.8};
  const float raw[7] = {0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f};  // no motion, no turn of its own
  const Action act = sanitize_action(raw);
  PlanRules follow = plan_rules_for(Style::kFollow);
  ASSERT_TRUE(follow.tight_framing);
  follow.keep_distance = false;  // the framing alone: the waypoint stays where the camera is
  follow.approach_gain = 0.0;
  const Waypoint tight = plan_next_waypoint(config, planner, pose, q, &act, follow);
  EXPECT_NEAR(tight.yaw_rad, kTightFramingGain * (off - kTightFramingDeadBandRad), 1e-9);
  PlanRules loose = follow;
  loose.tight_framing = false;
  const Waypoint plain = plan_next_waypoint(config, planner, pose, q, &act, loose);
  EXPECT_NEAR(plain.yaw_rad, config.framing_gain * (off - config.framing_dead_band_rad), 1e-9);
  // Before the first action: the whole error beyond the style's dead band.
  EXPECT_NEAR(plan_next_waypoint(config, planner, pose, q, nullptr, follow).yaw_rad, off - kTightFramingDeadBandRad, 1e-9);
  EXPECT_NEAR(plan_next_waypoint(config, planner, pose, q, nullptr, loose).yaw_rad, off - config.framing_dead_band_rad, 1e-9);
  for (Style style : {Style::kFlyBy, Style::kFlyThrough, Style::kOrbiting, Style::kSuperDolly})
    EXPECT_FALSE(plan_rules_for(style).tight_framing) << to_string(style);
}

TEST(SetpointProperty, FAPP022_RandomNanAndInfiniteNetworkOutputsNeverLeaveTheRuntimeOutOfLimits) {
  const SafetyLimits lim{};
  ASSERT_EQ(validate(lim), nullptr);
  SafetySupervisor sup(lim);
  const TrackingConfig tracking{};
  const PlannerConfig planner = planner_stepping(0.5);  // as FilmApp sets it
  FilmConfig& config = default_config();  // only intrinsics and framing are used by the planner
  Gen g(0x5EED0F1Dull);
  const int n_cases = IMITFILM_FAPP_PROPERTY_CASES;
  std::uint64_t nonfinite_outputs = 0, nonfinite_components = 0, nonfinite_waypoints = 0,
                nonfinite_wanted = 0, sent = 0, limited = 0, nonfinite_position = 0;
  std::uint64_t states[5] = {};
  rt::TimeNs now = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n_cases; ++i) {
    now += 20 * rt::kNsPerMs;
    float raw[7];
    bool bad = false;
    for (float& x : raw) {
      x = g.component();
      if (!std::isfinite(x)) {
        bad = true;
        ++nonfinite_components;
      }
    }
    nonfinite_outputs += bad ? 1 : 0;
    config.framing_gain = g.uni(0.0, 1.0);
    config.framing_dead_band_rad = g.uni(0.0, 0.3);

    const Action act = sanitize_action(raw);
    const CameraPose pose{Vec3{g.uni(-130, 130), g.uni(-130, 130), g.uni(-5, 80)}, g.uni(-kPi, kPi),
                          g.uni(planner.min_gimbal_pitch_rad, planner.max_gimbal_pitch_rad)};
    Vec3 q{pose.position_m.x + g.uni(-40, 40), pose.position_m.y + g.uni(-40, 40), g.uni(0.0, 2.0)};
    q.x = g.wild(q.x);
    q.y = g.wild(q.y);
    q.z = g.wild(q.z);
    const Waypoint wp = plan_next_waypoint(config, planner, pose, q, g.chance(0.9) ? &act : nullptr);
    if (!finite(wp.position_m) || !fin(wp.yaw_rad) || !fin(wp.gimbal_pitch_rad)) ++nonfinite_waypoints;

    // The drone has moved a little since the plan; sometimes its position is not trustworthy.
    SafetyInputs in;
    in.now_ns = now;
    in.position_m = Vec3{pose.position_m.x + g.uni(-1, 1), pose.position_m.y + g.uni(-1, 1),
                         pose.position_m.z + g.uni(-1, 1)};
    if (g.chance(0.03)) {
      in.position_m.x = g.chance(0.5) ? kNan : kInf;
      ++nonfinite_position;
    }
    in.velocity_m_s = Vec3{g.uni(-8, 8), g.uni(-8, 8), g.uni(-3, 3)};
    in.yaw_rad = g.wild(rt::det::wrap_pi(pose.yaw_rad + g.uni(-0.2, 0.2)));
    in.gimbal_pitch_rad = g.wild(pose.pitch_rad + g.uni(-0.05, 0.05));
    double since_plan_s = g.uni(0.0, 1.0);
    switch (g.pick(10)) {
      case 0: since_plan_s = 0.0; break;
      case 1: since_plan_s = -g.uni(0.0, 1e3); break;
      case 2: since_plan_s = g.uni(1e3, 1e12); break;
      case 3: since_plan_s = g.chance(0.5) ? kNan : (g.chance(0.5) ? kInf : -kInf); break;
      default: break;
    }
    const Setpoint wanted = track_waypoint(tracking, wp, since_plan_s, in.position_m, in.yaw_rad, in.gimbal_pitch_rad);
    if (!fin(wanted.vx_m_s) || !fin(wanted.vy_m_s) || !fin(wanted.vz_m_s) || !fin(wanted.yaw_rate_rad_s) ||
        !fin(wanted.gimbal_pitch_rate_rad_s)) {
      ++nonfinite_wanted;
    }

    in.last_telemetry_ns = now - static_cast<rt::TimeNs>(g.chance(0.9) ? g.uni(0, 1.5e8) : g.uni(0, 5e8));
    in.subject_visible = g.chance(0.8);
    in.subject_last_seen_ns = now - static_cast<rt::TimeNs>(g.chance(0.9) ? g.uni(0, 5e8) : g.uni(0, 6e9));
    in.subject_position_m = g.chance(0.95) ? Vec3{q.x, q.y, q.z - 0.875} : Vec3{kNan, kNan, kNan};
    in.subject_height_m = 1.75;
    in.have_authority = !g.chance(0.002);
    in.rc_in_f_mode = !g.chance(0.002);
    in.battery_percent = g.chance(0.99) ? g.uni(25, 100) : g.uni(0, 25);
    in.consecutive_vision_misses = g.chance(0.98) ? 0u : static_cast<std::uint32_t>(g.pick(4));
    in.operator_end = g.chance(0.001);
    in.operator_resume = g.chance(0.05);
    // Ended is final in a flight; start a new one now and then so every state is visited.
    if (sup.state() == SafetyState::kEnded && g.chance(0.05)) sup.reset();

    const SafeCommand cmd = sup.step(in, wanted);
    ++states[static_cast<int>(cmd.state)];
    sent += cmd.send ? 1 : 0;
    limited += cmd.limited != 0 ? 1 : 0;
    const Setpoint& s = cmd.setpoint;
    ASSERT_TRUE(fin(s.vx_m_s) && fin(s.vy_m_s) && fin(s.vz_m_s) && fin(s.yaw_rate_rad_s) &&
                fin(s.gimbal_pitch_rate_rad_s))
        << "case " << i;
    ASSERT_LE(std::hypot(s.vx_m_s, s.vy_m_s), lim.max_horizontal_speed_m_s * (1 + 1e-12)) << "case " << i;
    ASSERT_LE(std::fabs(s.vz_m_s), lim.max_vertical_speed_m_s) << "case " << i;
    ASSERT_LE(std::fabs(s.yaw_rate_rad_s), lim.max_yaw_rate_rad_s) << "case " << i;
    ASSERT_LE(std::fabs(s.gimbal_pitch_rate_rad_s), lim.max_gimbal_pitch_rate_rad_s) << "case " << i;

    // What the link task puts on the wire.
    const hal::dji::Setpoint d = to_dji_setpoint(s);
    const hal::dji::GimbalSpeed gs = to_dji_gimbal_speed(s.gimbal_pitch_rate_rad_s);
    ASSERT_EQ(d.flag, 0x48) << "case " << i;
    ASSERT_TRUE(std::isfinite(d.x) && std::isfinite(d.y) && std::isfinite(d.z) && std::isfinite(d.yaw)) << "case " << i;
    ASSERT_LE(std::hypot(static_cast<double>(d.x), static_cast<double>(d.y)), 8.0 * (1 + 1e-6)) << "case " << i;
    ASSERT_LE(std::fabs(d.z), 3.0f) << "case " << i;
    ASSERT_LE(std::fabs(d.yaw), 90.0f * (1 + 1e-6f)) << "case " << i;  // deg/s
    ASSERT_LE(std::abs(gs.pitch_ddeg_s), 900) << "case " << i;          // 0.1 deg/s
    ASSERT_EQ(gs.yaw_ddeg_s, 0);
    ASSERT_EQ(gs.roll_ddeg_s, 0);
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "[FAPP-022] %d network outputs in %.3f s: %llu with a non-finite component (%llu non-finite components), "
      "%llu non-finite waypoints, %llu non-finite wanted setpoints, %llu non-finite positions; sent %llu, limited %llu; "
      "states active %llu hover %llu silent %llu hold %llu ended %llu\n",
      n_cases, secs, static_cast<unsigned long long>(nonfinite_outputs),
      static_cast<unsigned long long>(nonfinite_components), static_cast<unsigned long long>(nonfinite_waypoints),
      static_cast<unsigned long long>(nonfinite_wanted), static_cast<unsigned long long>(nonfinite_position),
      static_cast<unsigned long long>(sent), static_cast<unsigned long long>(limited),
      static_cast<unsigned long long>(states[0]), static_cast<unsigned long long>(states[1]),
      static_cast<unsigned long long>(states[2]), static_cast<unsigned long long>(states[3]),
      static_cast<unsigned long long>(states[4]));
  // The generator really produced the hard cases, and the supervisor really was in every state.
  EXPECT_GT(nonfinite_outputs, static_cast<std::uint64_t>(n_cases) / 2);
  EXPECT_GT(nonfinite_wanted, 0u);
  for (std::uint64_t c : states) EXPECT_GT(c, 0u);
  EXPECT_GT(limited, 0u);
}

// A fly-through aims its line of travel at the subject while the subject is ahead (sideways, the
// camera's yaw and pitch stay the network's), and flies on once it has passed.
TEST(SetpointProperty, FAPP040_FlyThroughAimsAtTheSubjectWhileItIsAhead) {
  const PlannerConfig planner = planner_stepping(0.25);
  FilmConfig& config = default_config();
  const CameraPose pose{Vec3{0.0, 0.0, 5.0}, 0.0, -0.2};
  const float raw[7] = {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.03f};  // straight ahead
  const Action act = sanitize_action(raw);
  const PlanRules rules = plan_rules_for(Style::kFlyThrough);
  EXPECT_TRUE(rules.aim_at_subject);
  PlanRules unaimed = rules;
  unaimed.aim_at_subject = false;
  const Vec3 ahead_left{10.0, 3.0, 0.9};
  const Waypoint line = plan_next_waypoint(config, planner, pose, ahead_left, &act, unaimed);
  const Waypoint aimed = plan_next_waypoint(config, planner, pose, ahead_left, &act, rules);
  EXPECT_DOUBLE_EQ(line.position_m.y, 0.0);
  EXPECT_GT(aimed.position_m.y, 0.1);  // towards the subject's side
  EXPECT_LE(norm(aimed.position_m - pose.position_m), planner.max_speed_m_s * planner.step_s + 1e-9);
  EXPECT_DOUBLE_EQ(aimed.yaw_rad, line.yaw_rad);
  EXPECT_DOUBLE_EQ(aimed.gimbal_pitch_rad, line.gimbal_pitch_rad);
  EXPECT_DOUBLE_EQ(aimed.position_m.z, line.position_m.z);
  const Vec3 behind_left{-10.0, 3.0, 0.9};
  const Waypoint passed = plan_next_waypoint(config, planner, pose, behind_left, &act, rules);
  const Waypoint passed_line = plan_next_waypoint(config, planner, pose, behind_left, &act, unaimed);
  EXPECT_DOUBLE_EQ(passed.position_m.y, passed_line.position_m.y);
  // Flying low towards a subject within kPassOverRadius_m of the line: climbs towards
  // kPassOverClearance_m over its head before the pass; one farther to the side: no climb.
  const CameraPose low{Vec3{0.0, 0.0, 3.0}, 0.0, -0.2};
  const double over = ahead_left.z + 0.5 * config.subject_height_m + kPassOverClearance_m;
  const Waypoint climbing = plan_next_waypoint(config, planner, low, ahead_left, &act, rules);
  EXPECT_GT(climbing.position_m.z, 3.0);
  EXPECT_LE(climbing.position_m.z, over + 1e-9);
  EXPECT_LE(norm(climbing.position_m - low.position_m), planner.max_speed_m_s * planner.step_s + 1e-9);
  // (Without the aiming here, which would turn the line towards the subject and so over it.)
  const Vec3 wide{10.0, kPassOverRadius_m + 1.0, 0.9};
  PlanRules flat = unaimed;
  flat.pass_over = false;
  const Waypoint level = plan_next_waypoint(config, planner, low, wide, &act, unaimed);
  const Waypoint level_line = plan_next_waypoint(config, planner, low, wide, &act, flat);
  EXPECT_DOUBLE_EQ(level.position_m.z, level_line.position_m.z);
  EXPECT_GT(plan_next_waypoint(config, planner, low, ahead_left, &act, unaimed).position_m.z, 3.0);
  // A fly-by passes over the same way (its line is not bent sideways: the climb keeps x and y).
  const PlanRules fly_by = plan_rules_for(Style::kFlyBy);
  EXPECT_TRUE(fly_by.pass_over && rules.pass_over);
  PlanRules fly_by_level = fly_by;
  fly_by_level.pass_over = false;
  const Waypoint by = plan_next_waypoint(config, planner, low, ahead_left, &act, fly_by);
  const Waypoint by_level = plan_next_waypoint(config, planner, low, ahead_left, &act, fly_by_level);
  EXPECT_GT(by.position_m.z, by_level.position_m.z);
  EXPECT_LE(by.position_m.z, over + 1e-9);
  for (Style other : {Style::kFollow, Style::kOrbiting, Style::kSuperDolly}) {
    EXPECT_FALSE(plan_rules_for(other).pass_over) << to_string(other);
  }
  for (Style other : {Style::kFlyBy, Style::kFollow, Style::kOrbiting, Style::kSuperDolly}) {
    EXPECT_FALSE(plan_rules_for(other).aim_at_subject) << to_string(other);
  }
}

// An orbit holds a circle round the subject: the first moving step fixes the radius the network's s
// asks for (at the waypoint's height), the height, the sense of the step round the subject and the
// rate; later steps go round the subject's predicted centre by rate x step at that radius, whatever v
// says, and follow the subject when it walks. The rate is kOrbitRate, at least kOrbitMinSweepRad in
// the segment, at most kOrbitMaxSpeed round the circle; the radius is kept within its limits. No
// other style holds a circle.
TEST(SetpointProperty, FAPP048_AnOrbitHoldsACircleRoundTheSubject) {
  const PlannerConfig planner = planner_stepping(0.5);
  FilmConfig& config = default_config();
  const PlanRules orbit = plan_rules_for(Style::kOrbiting);
  ASSERT_TRUE(orbit.hold_orbit);
  const Vec3 q{0.0, 0.0, 1.0};  // the subject's centre
  // 10 m east of the subject, 4 m up, looking at it; the network steps sideways, north (counter-
  // clockwise seen from above), and asks for the subject at 0.1 of the image.
  const CameraPose start{Vec3{10.0, 0.0, 5.0}, 3.14159265358979, -0.3};
  const float raw[7] = {0.0f, 0.0f, 0.0f, 0.0f, -1.0f, 0.0f, 0.1f};  // v to the camera's right: north
  const Action act = sanitize_action(raw);
  HeldOrbit circle;
  circle.segment_s = 20.0;
  const Waypoint first = plan_next_waypoint(config, planner, start, q, &act, orbit, nullptr, nullptr, true, &circle);
  ASSERT_TRUE(circle.set);
  const double dz = first.position_m.z - q.z;
  EXPECT_NEAR(circle.radius_m, std::sqrt(first.target_distance_m * first.target_distance_m - dz * dz), 1e-9);
  EXPECT_DOUBLE_EQ(circle.sense, 1.0);
  EXPECT_DOUBLE_EQ(circle.rate_rad_s, std::fmin(kOrbitRate, kOrbitMaxSpeed / circle.radius_m));
  // The waypoint: on the circle, kOrbitRate x step round from the drone's bearing (0), within the step.
  const double b = circle.rate_rad_s * planner.step_s;
  const Vec3 on{circle.radius_m * std::cos(b), circle.radius_m * std::sin(b), circle.height_m};
  const double room = planner.max_speed_m_s * planner.step_s;
  if (norm(on - start.position_m) <= room) {
    EXPECT_NEAR(norm(first.position_m - on), 0.0, 1e-9);
  } else {
    EXPECT_NEAR(norm(first.position_m - start.position_m), room, 1e-9);
  }
  // On the circle, with v now pointing straight at the subject: the next step goes on round it, not in.
  const HeldOrbit held = circle;
  const CameraPose there{Vec3{circle.radius_m, 0.0, circle.height_m + 1.0}, 3.14159265358979, -0.3};  // 1 m up
  const float in[7] = {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.5f};
  const Action towards = sanitize_action(in);
  const Waypoint next = plan_next_waypoint(config, planner, there, q, &towards, orbit, nullptr, nullptr, true, &circle);
  EXPECT_DOUBLE_EQ(circle.radius_m, held.radius_m);  // fixed once
  EXPECT_NEAR(std::hypot(next.position_m.x - q.x, next.position_m.y - q.y), circle.radius_m, 1e-9);
  EXPECT_NEAR(std::atan2(next.position_m.y, next.position_m.x), b, 1e-9);
  EXPECT_DOUBLE_EQ(next.position_m.z, circle.height_m);  // back to the held height
  // The subject walks 3 m north: the circle goes with it.
  const Vec3 walked{0.0, 3.0, 1.0};
  const Waypoint along =
      plan_next_waypoint(config, planner, there, walked, &towards, orbit, nullptr, nullptr, true, &circle);
  EXPECT_NEAR(std::hypot(along.position_m.x - walked.x, along.position_m.y - walked.y), circle.radius_m, 1e-9);
  // A step to the other side (south) fixes the clockwise sense.
  const float south[7] = {0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.1f};
  const Action cw = sanitize_action(south);
  HeldOrbit other;
  plan_next_waypoint(config, planner, start, q, &cw, orbit, nullptr, nullptr, true, &other);
  EXPECT_DOUBLE_EQ(other.sense, -1.0);
  // A short segment sweeps at least kOrbitMinSweepRad; a far subject is gone round at kOrbitMaxSpeed.
  HeldOrbit short_one;
  short_one.segment_s = 4.0;
  plan_next_waypoint(config, planner, start, q, &act, orbit, nullptr, nullptr, true, &short_one);
  EXPECT_DOUBLE_EQ(short_one.rate_rad_s, std::fmin(kOrbitMinSweepRad / 4.0, kOrbitMaxSpeed / short_one.radius_m));
  EXPECT_GT(short_one.rate_rad_s, kOrbitRate);
  const float tiny[7] = {0.0f, 0.0f, 0.0f, 0.0f, -1.0f, 0.0f, 0.03f};  // a small subject: a wide circle
  const Action wide = sanitize_action(tiny);
  HeldOrbit far;
  plan_next_waypoint(config, planner, CameraPose{Vec3{40.0, 0.0, 5.0}, 3.14159265358979, -0.1}, q, &wide, orbit,
                     nullptr, nullptr, true, &far);
  ASSERT_TRUE(far.set);
  EXPECT_NEAR(far.rate_rad_s * far.radius_m, kOrbitMaxSpeed, 1e-9);
  // A subject wanted larger than the keep-out allows: the radius stops at kOrbitMinRadius_m.
  const float huge[7] = {0.0f, 0.0f, 0.0f, 0.7f, -0.7f, 0.0f, 0.9f};  // in and round
  const Action close = sanitize_action(huge);
  HeldOrbit near;
  plan_next_waypoint(config, planner, CameraPose{Vec3{5.0, 0.0, 2.0}, 3.14159265358979, -0.1}, q, &close, orbit,
                     nullptr, nullptr, true, &near);
  ASSERT_TRUE(near.set);
  EXPECT_DOUBLE_EQ(near.radius_m, kOrbitMinRadius_m);
  // Before the first action, and without a circle to keep, nothing is fixed; no other style holds one.
  HeldOrbit unset;
  plan_next_waypoint(config, planner, start, q, nullptr, orbit, nullptr, nullptr, true, &unset);
  EXPECT_FALSE(unset.set);
  for (Style style : {Style::kFlyBy, Style::kFlyThrough, Style::kFollow, Style::kSuperDolly}) {
    EXPECT_FALSE(plan_rules_for(style).hold_orbit) << to_string(style);
    HeldOrbit none;
    plan_next_waypoint(config, planner, start, q, &act, plan_rules_for(style), nullptr, nullptr, true, &none);
    EXPECT_FALSE(none.set) << to_string(style);
  }
}

// The planner's s stays within the demo's framing; an orbit's within kSteadyFraming of the median.
TEST(SetpointProperty, FAPP041_OnScreenHeightStaysWithinTheDemosFramingAndAnOrbitsNearItsMedian) {
  StyleSegment seg{};
  seg.framing_s = 0.20f;
  seg.framing_range[0] = 0.10f;
  seg.framing_range[1] = 0.30f;
  const PlanRules follow = plan_rules_for(Style::kFollow);
  const PlanRules orbit = plan_rules_for(Style::kOrbiting);
  EXPECT_TRUE(orbit.steady_distance);
  EXPECT_FALSE(follow.steady_distance);
  EXPECT_DOUBLE_EQ(within_demo_framing(seg, follow, 0.05), 0.85 * 0.10f);
  EXPECT_DOUBLE_EQ(within_demo_framing(seg, follow, 0.5), 0.30f / 0.85);
  EXPECT_DOUBLE_EQ(within_demo_framing(seg, follow, 0.12), 0.12);
  EXPECT_DOUBLE_EQ(within_demo_framing(seg, orbit, 0.12), kSteadyFraming * 0.20f);
  EXPECT_DOUBLE_EQ(within_demo_framing(seg, orbit, 0.30), 0.20f / kSteadyFraming);
  EXPECT_DOUBLE_EQ(within_demo_framing(seg, orbit, 0.21), 0.21);
  StyleSegment no_range = seg;
  no_range.framing_range[0] = no_range.framing_range[1] = 0.0f;
  EXPECT_DOUBLE_EQ(within_demo_framing(no_range, follow, 0.05), 0.85 * 0.20f);
  StyleSegment unknown{};
  EXPECT_DOUBLE_EQ(within_demo_framing(unknown, orbit, 0.05), 0.05);
  for (Style other : {Style::kFlyBy, Style::kFlyThrough, Style::kFollow, Style::kSuperDolly}) {
    EXPECT_FALSE(plan_rules_for(other).steady_distance) << to_string(other);
  }
}

}  // namespace
}  // namespace imitfilm::film::app
