// SAF-001..SAF-012 the safety supervisor: each fault condition of DESIGN.md section 7 reaches its
// state, and no setpoint that leaves it is ever non-finite or outside the limits.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "film/safety/safety_supervisor.hpp"

namespace imitfilm::film {
namespace {

constexpr rt::TimeNs kMs = rt::kNsPerMs;

SafetyInputs nominal(rt::TimeNs now) {
  SafetyInputs in;
  in.now_ns = now;
  in.last_telemetry_ns = now - 10 * kMs;
  in.position_m = {10, 0, 10};
  in.subject_visible = true;
  in.subject_last_seen_ns = now;
  in.subject_position_m = {0, 0, 0};
  return in;
}

TEST(SafetySupervisor, SAF001_NominalPassesTheWantedSetpoint) {
  SafetySupervisor s(SafetyLimits{});
  const Setpoint want{1.0, -0.5, 0.2, 0.3, 0.1};
  const SafeCommand c = s.step(nominal(1000 * kMs), want);
  EXPECT_EQ(c.state, SafetyState::kActive);
  EXPECT_TRUE(c.send);
  EXPECT_DOUBLE_EQ(c.setpoint.vx_m_s, 1.0);
  EXPECT_DOUBLE_EQ(c.setpoint.vy_m_s, -0.5);
  EXPECT_DOUBLE_EQ(c.setpoint.yaw_rate_rad_s, 0.3);
  EXPECT_EQ(c.limited, 0u);
}

// The fault matrix: each condition, alone, from the active state.
struct Fault {
  const char* name;
  void (*apply)(SafetyInputs&);
  SafetyState expected;
  SafetyReason reason;
};
const Fault kFaults[] = {
    {"subject lost 1 s", [](SafetyInputs& in) { in.subject_visible = false; in.subject_last_seen_ns = in.now_ns - 1000 * kMs; },
     SafetyState::kHover, SafetyReason::kSubjectLost},
    {"subject lost 5 s", [](SafetyInputs& in) { in.subject_visible = false; in.subject_last_seen_ns = in.now_ns - 5000 * kMs; },
     SafetyState::kEnded, SafetyReason::kSubjectLostTooLong},
    {"telemetry silent 200 ms", [](SafetyInputs& in) { in.last_telemetry_ns = in.now_ns - 201 * kMs; },
     SafetyState::kSilent, SafetyReason::kTelemetrySilent},
    {"authority lost", [](SafetyInputs& in) { in.have_authority = false; }, SafetyState::kEnded, SafetyReason::kAuthorityLost},
    {"RC out of F mode", [](SafetyInputs& in) { in.rc_in_f_mode = false; }, SafetyState::kEnded, SafetyReason::kRcNotInFMode},
    {"battery low", [](SafetyInputs& in) { in.battery_percent = 12; }, SafetyState::kEnded, SafetyReason::kBatteryLow},
    {"battery unknown (NaN)", [](SafetyInputs& in) { in.battery_percent = NAN; }, SafetyState::kEnded, SafetyReason::kBatteryLow},
    {"two vision deadlines missed", [](SafetyInputs& in) { in.consecutive_vision_misses = 2; }, SafetyState::kEnded,
     SafetyReason::kVisionDeadlinesMissed},
    {"operator end", [](SafetyInputs& in) { in.operator_end = true; }, SafetyState::kEnded, SafetyReason::kOperatorEnd},
};

TEST(SafetySupervisor, SAF002_EveryFaultReachesItsState) {
  for (const Fault& f : kFaults) {
    SafetySupervisor s(SafetyLimits{});
    s.step(nominal(10000 * kMs), Setpoint{1, 1, 0, 0, 0});
    SafetyInputs in = nominal(10020 * kMs);
    f.apply(in);
    const SafeCommand c = s.step(in, Setpoint{3, 0, 1, 0.5, 0});
    EXPECT_EQ(c.state, f.expected) << f.name;
    EXPECT_EQ(c.reason, f.reason) << f.name;
    if (f.expected == SafetyState::kSilent) {
      EXPECT_FALSE(c.send) << f.name;
    } else {
      EXPECT_TRUE(c.send) << f.name;
      EXPECT_DOUBLE_EQ(c.setpoint.vx_m_s, 0.0) << f.name << ": a fault state hovers";
      EXPECT_DOUBLE_EQ(c.setpoint.vz_m_s, 0.0) << f.name;
      // A hover for a lost subject still turns the camera to look for it; nothing else turns.
      EXPECT_DOUBLE_EQ(c.setpoint.yaw_rate_rad_s, f.expected == SafetyState::kHover ? 0.5 : 0.0) << f.name;
    }
  }
}

TEST(SafetySupervisor, SAF003_OneMissedVisionDeadlineIsNotEnough) {
  SafetySupervisor s(SafetyLimits{});
  SafetyInputs in = nominal(0);
  in.consecutive_vision_misses = 1;
  EXPECT_EQ(s.step(in, Setpoint{}).state, SafetyState::kActive);
}

TEST(SafetySupervisor, SAF004_HoverReturnsToActiveWhenTheSubjectIsSeenAgain) {
  SafetySupervisor s(SafetyLimits{});
  SafetyInputs in = nominal(10000 * kMs);
  in.subject_visible = false;
  in.subject_last_seen_ns = 8800 * kMs;
  EXPECT_EQ(s.step(in, Setpoint{}).state, SafetyState::kHover);
  in = nominal(10100 * kMs);
  const SafeCommand c = s.step(in, Setpoint{1, 0, 0, 0, 0});
  EXPECT_EQ(c.state, SafetyState::kActive);
  EXPECT_EQ(c.reason, SafetyReason::kSubjectFound);
}

// A lost subject's hover holds the place but lets the search turn through, inside the limits.
TEST(SafetySupervisor, SAF008_HoverForALostSubjectTurnsInPlace) {
  SafetySupervisor s(SafetyLimits{});
  SafetyInputs in = nominal(10000 * kMs);
  in.subject_visible = false;
  in.subject_last_seen_ns = 8800 * kMs;
  const SafeCommand c = s.step(in, Setpoint{5.0, -4.0, 2.0, 0.7, -0.2});
  ASSERT_EQ(c.state, SafetyState::kHover);
  EXPECT_DOUBLE_EQ(c.setpoint.vx_m_s, 0.0);
  EXPECT_DOUBLE_EQ(c.setpoint.vy_m_s, 0.0);
  EXPECT_DOUBLE_EQ(c.setpoint.vz_m_s, 0.0);
  EXPECT_DOUBLE_EQ(c.setpoint.yaw_rate_rad_s, 0.7);
  EXPECT_DOUBLE_EQ(c.setpoint.gimbal_pitch_rate_rad_s, -0.2);
  // The yaw limit holds while searching, and a non-finite turn is no turn.
  in.now_ns += 20 * kMs;
  EXPECT_DOUBLE_EQ(s.step(in, Setpoint{0, 0, 0, 10.0, 0}).setpoint.yaw_rate_rad_s, SafetyLimits{}.max_yaw_rate_rad_s);
  in.now_ns += 20 * kMs;
  EXPECT_DOUBLE_EQ(s.step(in, Setpoint{0, 0, 0, NAN, 0}).setpoint.yaw_rate_rad_s, 0.0);
  // Telemetry back after silence (kHold) does not turn.
  SafetySupervisor t(SafetyLimits{});
  SafetyInputs silent = nominal(10000 * kMs);
  silent.last_telemetry_ns = 9700 * kMs;
  t.step(silent, Setpoint{});
  const SafeCommand hold = t.step(nominal(10100 * kMs), Setpoint{0, 0, 0, 0.7, -0.2});
  ASSERT_EQ(hold.state, SafetyState::kHold);
  EXPECT_DOUBLE_EQ(hold.setpoint.yaw_rate_rad_s, 0.0);
  EXPECT_DOUBLE_EQ(hold.setpoint.gimbal_pitch_rate_rad_s, 0.0);
}

TEST(SafetySupervisor, SAF005_TelemetryBackAfterSilenceHoldsUntilResume) {
  SafetySupervisor s(SafetyLimits{});
  SafetyInputs in = nominal(10000 * kMs);
  in.last_telemetry_ns = 9700 * kMs;
  EXPECT_EQ(s.step(in, Setpoint{1, 0, 0, 0, 0}).state, SafetyState::kSilent);
  in = nominal(10100 * kMs);
  SafeCommand c = s.step(in, Setpoint{1, 0, 0, 0, 0});
  EXPECT_EQ(c.state, SafetyState::kHold);
  EXPECT_TRUE(c.send);
  EXPECT_DOUBLE_EQ(c.setpoint.vx_m_s, 0.0);
  in = nominal(10200 * kMs);
  EXPECT_EQ(s.step(in, Setpoint{1, 0, 0, 0, 0}).state, SafetyState::kHold);
  in.operator_resume = true;
  EXPECT_EQ(s.step(in, Setpoint{1, 0, 0, 0, 0}).state, SafetyState::kActive);
}

TEST(SafetySupervisor, SAF006_EndedIsFinal) {
  SafetySupervisor s(SafetyLimits{});
  SafetyInputs in = nominal(0);
  in.have_authority = false;
  EXPECT_EQ(s.step(in, Setpoint{}).state, SafetyState::kEnded);
  in = nominal(100 * kMs);
  in.operator_resume = true;
  EXPECT_EQ(s.step(in, Setpoint{2, 0, 0, 0, 0}).state, SafetyState::kEnded);
}

TEST(SafetySupervisor, SAF007_GeofenceAltitudeAndSubjectKeepOut) {
  SafetySupervisor s(SafetyLimits{});
  // At the fence flying outwards: outward component removed.
  SafetyInputs in = nominal(0);
  in.position_m = {99.5, 0, 10};
  SafeCommand c = s.step(in, Setpoint{5, 1, 0, 0, 0});
  EXPECT_LE(c.setpoint.vx_m_s, 0.5 + 1e-9);
  EXPECT_TRUE(c.limited & kLimitGeofence);
  // Outside the fence with no command: flies back in.
  in.position_m = {104, 0, 10};
  c = s.step(in, Setpoint{});
  EXPECT_LT(c.setpoint.vx_m_s, 0.0);
  // Below the floor: climbs even while hovering.
  in = nominal(0);
  in.position_m = {10, 0, 1.0};
  c = s.step(in, Setpoint{0, 0, -2, 0, 0});
  EXPECT_GT(c.setpoint.vz_m_s, 0.0);
  // Above the ceiling: no climbing.
  in.position_m = {10, 0, 59.8};
  c = s.step(in, Setpoint{0, 0, 3, 0, 0});
  EXPECT_LE(c.setpoint.vz_m_s, 0.2 + 1e-9);
  // Flying at the subject at head height from 3.5 m: stopped at 3 m.
  in = nominal(0);
  in.position_m = {3.5, 0, 1.5};
  c = s.step(in, Setpoint{-4, 0, 0, 0, 0});
  EXPECT_GE(c.setpoint.vx_m_s, -0.5 - 1e-9);
  EXPECT_TRUE(c.limited & kLimitSubjectDistance);
  // Passing over the subject 2 m above its head is allowed; lower, it must climb.
  in.position_m = {1.0, 0, 1.75 + 2.5};
  c = s.step(in, Setpoint{-4, 0, 0, 0, 0});
  EXPECT_DOUBLE_EQ(c.setpoint.vx_m_s, -4.0);
  in.position_m = {1.0, 0, 2.5};
  c = s.step(in, Setpoint{-4, 0, -1, 0, 0});
  EXPECT_GT(c.setpoint.vz_m_s, 0.0);
  EXPECT_TRUE(c.limited & kLimitOverhead);
  // A fast pass: 4 m out at 8 m/s straight over the subject, 0.75 m below the clearance. The
  // look-ahead's end point (4 m beyond) is outside the cylinder, but the path crosses it: the
  // approach is held at the cylinder and the drone climbs.
  in.position_m = {0.0, 4.0, 3.0};
  c = s.step(in, Setpoint{0, -8, 0, 0, 0});
  EXPECT_GE(c.setpoint.vy_m_s, -1.0 - 1e-9);
  EXPECT_GT(c.setpoint.vz_m_s, 0.0);
  EXPECT_TRUE(c.limited & kLimitSubjectDistance);
  EXPECT_TRUE(c.limited & kLimitOverhead);
  // The same pass 3.5 m to the side never comes within 3 m: untouched.
  in.position_m = {3.5, 4.0, 3.0};
  c = s.step(in, Setpoint{0, -8, 0, 0, 0});
  EXPECT_DOUBLE_EQ(c.setpoint.vy_m_s, -8.0);
  EXPECT_DOUBLE_EQ(c.setpoint.vz_m_s, 0.0);
  EXPECT_EQ(c.limited, 0u);
  // Moving away from the subject from inside the cylinder is not held.
  in.position_m = {0.0, 2.0, 3.0};
  c = s.step(in, Setpoint{0, 4, 0, 0, 0});
  EXPECT_DOUBLE_EQ(c.setpoint.vy_m_s, 4.0);
}

double pick(std::mt19937_64& rng) {
  static const double kSpecial[] = {NAN, INFINITY, -INFINITY, 1e308, -1e308, 0.0, -0.0, 1e-300};
  std::uniform_int_distribution<int> kind(0, 9);
  const int k = kind(rng);
  if (k < 2) return kSpecial[std::uniform_int_distribution<int>(0, 7)(rng)];
  if (k < 4) return std::uniform_real_distribution<double>(-1e6, 1e6)(rng);
  return std::uniform_real_distribution<double>(-20, 20)(rng);
}

// SAF-010: 100,000 random, NaN and infinite network outputs (and states): every setpoint that
// leaves the supervisor is finite and within the rate limits, and never flies further out of the
// fence or the altitude band than it already is.
TEST(SafetySupervisor, SAF010_PropertyEverySetpointIsFiniteAndWithinLimits) {
  const SafetyLimits L{};
  ASSERT_EQ(validate(L), nullptr);
  SafetySupervisor s(L);
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> pos(-120, 120);
  std::uniform_real_distribution<double> alt(-5, 70);
  std::uniform_int_distribution<int> coin(0, 19);
  int checked = 0;
  for (int i = 0; i < 100000; ++i) {
    if (i % 997 == 0) s.reset();
    SafetyInputs in = nominal(static_cast<rt::TimeNs>(i) * 20 * kMs);
    in.position_m = coin(rng) == 0 ? Vec3{pick(rng), pick(rng), pick(rng)} : Vec3{pos(rng), pos(rng), alt(rng)};
    in.subject_position_m = coin(rng) == 0 ? Vec3{pick(rng), pick(rng), pick(rng)} : Vec3{pos(rng), pos(rng), 0};
    in.gimbal_pitch_rad = coin(rng) == 0 ? pick(rng) : -0.5;
    if (coin(rng) == 0) in.last_telemetry_ns -= 300 * kMs;
    const Setpoint want{pick(rng), pick(rng), pick(rng), pick(rng), pick(rng)};
    const SafeCommand c = s.step(in, want);
    const Setpoint& o = c.setpoint;
    ASSERT_TRUE(finite(o.vx_m_s) && finite(o.vy_m_s) && finite(o.vz_m_s) && finite(o.yaw_rate_rad_s) &&
                finite(o.gimbal_pitch_rate_rad_s))
        << "iteration " << i;
    ASSERT_LE(std::sqrt(o.vx_m_s * o.vx_m_s + o.vy_m_s * o.vy_m_s), L.max_horizontal_speed_m_s + 1e-9) << i;
    ASSERT_LE(std::abs(o.vz_m_s), L.max_vertical_speed_m_s + 1e-12) << i;
    ASSERT_LE(std::abs(o.yaw_rate_rad_s), L.max_yaw_rate_rad_s + 1e-12) << i;
    ASSERT_LE(std::abs(o.gimbal_pitch_rate_rad_s), L.max_gimbal_pitch_rate_rad_s + 1e-12) << i;
    if (!c.send) continue;
    if (finite(in.position_m)) {
      const Vec3 p = in.position_m;
      const double r = horizontal_norm(p);
      if (r >= L.geofence_radius_m) {
        ASSERT_LE(o.vx_m_s * p.x / r + o.vy_m_s * p.y / r, 1e-9) << "flies further out of the fence, " << i;
      }
      if (p.z <= L.min_altitude_m) {
        ASSERT_GE(o.vz_m_s, -1e-12) << i;
      }
      if (p.z >= L.max_altitude_m) {
        ASSERT_LE(o.vz_m_s, 1e-12) << i;
      }
    } else {
      ASSERT_EQ(o.vx_m_s, 0.0);
      ASSERT_EQ(o.vz_m_s, 0.0);
    }
    ++checked;
  }
  EXPECT_GT(checked, 80000);
}

TEST(SafetySupervisor, SAF011_NonsenseLimitsAreRefused) {
  SafetyLimits l;
  l.max_altitude_m = 1.0;
  EXPECT_NE(validate(l), nullptr);
  l = SafetyLimits{};
  l.max_horizontal_speed_m_s = NAN;
  EXPECT_NE(validate(l), nullptr);
  l = SafetyLimits{};
  l.subject_lost_end_ns = l.subject_lost_hover_ns;
  EXPECT_NE(validate(l), nullptr);
}

}  // namespace
}  // namespace imitfilm::film
