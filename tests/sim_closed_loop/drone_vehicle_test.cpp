// DroneVehicle: the M100 model behind the simulated FC's Vehicle interface. SCL-001..006.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/closed_loop/drone_vehicle.hpp"

namespace dji = imitfilm::hal::dji;
using namespace imitfilm::sim;

namespace {

constexpr double kDeg = kPi / 180.0;

DroneParams calm() {
  DroneParams p;
  p.gust.sigma_m_s2 = 0.0;  // no wind: exact directions
  return p;
}

CameraPose pose(double x, double y, double z, double yaw, double pitch) {
  CameraPose c;
  c.position_m = Vec3(x, y, z);
  c.yaw_rad = yaw;
  c.pitch_rad = pitch;
  return c;
}

dji::Setpoint setpoint(std::uint8_t flag, float x, float y, float z, float yaw) {
  dji::Setpoint sp;
  sp.flag = flag;
  sp.x = x, sp.y = y, sp.z = z, sp.yaw = yaw;
  return sp;
}

// Runs the vehicle for `seconds` in 1 ms FC steps, re-sending `sp` every 20 ms (50 Hz) when asked.
void fly(DroneVehicle& v, std::uint64_t& now_us, double seconds, const dji::Setpoint* sp) {
  const auto steps = static_cast<int>(std::lround(seconds * 1000));
  for (int i = 0; i < steps; ++i) {
    if (sp && now_us % 20000 == 0) v.apply_setpoint(*sp, now_us);
    v.step(now_us);
    now_us += 1000;
  }
}

}  // namespace

TEST(DroneVehicle, SCL_001_NorthVelocityMovesWorldYAndReportsNorth) {
  DroneVehicle v(calm(), GimbalParams{}, pose(1, 2, 4, 0.7, 0), 1);
  std::uint64_t now = 0;
  const auto sp = setpoint(dji::setpoint_flag::kVelocityYawRate, 2.0f, 0.0f, 0.0f, 0.0f);
  fly(v, now, 4.0, &sp);
  const DroneState& d = v.drone();
  EXPECT_GT(d.position_m.y() - 2.0, 5.0);  // about 2 m/s for 4 s minus the lag
  EXPECT_NEAR(d.position_m.x(), 1.0, 1e-6);
  EXPECT_NEAR(d.position_m.z(), 4.0, 1e-6);
  EXPECT_NEAR(d.velocity_m_s.y(), 2.0, 0.02);
  const auto s = v.state();
  EXPECT_DOUBLE_EQ(s.north_m, d.position_m.y());
  EXPECT_DOUBLE_EQ(s.east_m, d.position_m.x());
  EXPECT_DOUBLE_EQ(s.up_m, d.position_m.z());
  EXPECT_NEAR(s.v_north_m_s, 2.0, 0.02);
  EXPECT_NEAR(s.v_east_m_s, 0.0, 1e-9);
  EXPECT_TRUE(s.in_air);
  EXPECT_EQ(v.hover_fallbacks(), 0u);
}

TEST(DroneVehicle, SCL_001_EastAndClimbAndBodyFrame) {
  {
    DroneVehicle v(calm(), GimbalParams{}, pose(0, 0, 4, 0, 0), 1);
    std::uint64_t now = 0;
    const auto sp = setpoint(dji::setpoint_flag::kVelocityYawRate, 0.0f, -1.5f, 1.0f, 0.0f);
    fly(v, now, 3.0, &sp);
    EXPECT_LT(v.drone().position_m.x(), -2.5);  // east -1.5 m/s: world -x
    EXPECT_GT(v.drone().position_m.z(), 6.0);   // climbing 1 m/s
    EXPECT_NEAR(v.state().v_east_m_s, -1.5, 0.05);
    EXPECT_NEAR(v.state().v_up_m_s, 1.0, 0.05);
  }
  {
    // 0x4A body frame, nose pointing north (ENU yaw pi/2): forward = north.
    DroneVehicle v(calm(), GimbalParams{}, pose(0, 0, 4, kPi / 2, 0), 1);
    std::uint64_t now = 0;
    const auto sp = setpoint(0x4A, 2.0f, 0.0f, 0.0f, 0.0f);
    fly(v, now, 3.0, &sp);
    EXPECT_GT(v.drone().position_m.y(), 3.0);
    EXPECT_NEAR(v.drone().position_m.x(), 0.0, 1e-6);
  }
}

TEST(DroneVehicle, SCL_002_ClockwiseYawRateAndTelemetryYaw) {
  const double yaw0 = 0.4;
  DroneVehicle v(calm(), GimbalParams{}, pose(0, 0, 4, yaw0, 0), 1);
  EXPECT_NEAR(v.state().yaw_rad, kPi / 2 - yaw0, 1e-12);
  std::uint64_t now = 0;
  const auto sp = setpoint(dji::setpoint_flag::kVelocityYawRate, 0.0f, 0.0f, 0.0f, 30.0f);  // 30 deg/s clockwise
  fly(v, now, 2.0, &sp);
  const double yaw = v.drone().yaw_rad;
  EXPECT_LT(yaw, yaw0 - 40.0 * kDeg);  // ENU yaw decreases under a clockwise rate
  EXPECT_GT(yaw, yaw0 - 60.0 * kDeg);
  EXPECT_NEAR(v.drone().yaw_rate_rad_s, -30.0 * kDeg, 0.01);
  const auto s = v.state();
  EXPECT_NEAR(s.yaw_rad, wrap_angle(kPi / 2 - yaw), 1e-12);
  EXPECT_NEAR(s.yaw_rate_rad_s, 30.0 * kDeg, 0.01);  // clockwise positive
  EXPECT_NEAR(s.gimbal_yaw_deg, s.yaw_rad * 180.0 / kPi, 1e-9);
  EXPECT_EQ(s.gimbal_roll_deg, 0.0);
  // Heading wraps: west-facing aircraft (ENU yaw pi) reads -90 deg (clockwise from north).
  DroneVehicle w(calm(), GimbalParams{}, pose(0, 0, 4, kPi, 0), 1);
  EXPECT_NEAR(w.state().yaw_rad, -kPi / 2, 1e-12);
}

TEST(DroneVehicle, SCL_003_HoverWhenSetpointsStopAndOnUnsupportedFlags) {
  DroneVehicle v(calm(), GimbalParams{}, pose(0, 0, 4, 0, 0), 1);
  std::uint64_t now = 0;
  const auto sp = setpoint(dji::setpoint_flag::kVelocityYawRate, 3.0f, 0.0f, 0.0f, 20.0f);
  fly(v, now, 2.0, &sp);
  EXPECT_EQ(v.stale_holds(), 0u);  // re-sent every 20 ms: never stale
  EXPECT_NEAR(v.drone().velocity_m_s.y(), 3.0, 0.2);
  // Commands stop: held for 500 ms, then hover.
  fly(v, now, 0.45, nullptr);
  EXPECT_FLOAT_EQ(v.held_setpoint().x, 3.0f);
  EXPECT_EQ(v.stale_holds(), 0u);
  fly(v, now, 0.1, nullptr);
  EXPECT_EQ(v.stale_holds(), 1u);
  EXPECT_EQ(v.held_setpoint().x, 0.0f);
  EXPECT_EQ(v.held_setpoint().yaw, 0.0f);
  fly(v, now, 4.0, nullptr);
  EXPECT_LT(v.drone().velocity_m_s.norm(), 0.05);
  EXPECT_LT(std::abs(v.drone().yaw_rate_rad_s), 0.01);
  EXPECT_EQ(v.hover_fallbacks(), 1u);

  // A position-mode setpoint (0x90) and a NaN: hover, counted.
  fly(v, now, 0.02, &sp);
  v.apply_setpoint(setpoint(0x90, 5.0f, 5.0f, 0.0f, 0.0f), now);
  EXPECT_EQ(v.held_setpoint().x, 0.0f);
  v.apply_setpoint(setpoint(0x48, std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f, 0.0f), now);
  EXPECT_EQ(v.unsupported_setpoints(), 2u);
  EXPECT_EQ(v.hover_fallbacks(), 3u);
  fly(v, now, 1.0, nullptr);
  EXPECT_TRUE(std::isfinite(v.drone().position_m.x()));
}

TEST(DroneVehicle, SCL_004_GimbalSpeedIntegratesWithinTheMechanicalRange) {
  DroneVehicle v(calm(), GimbalParams{}, pose(0, 0, 4, 0, 0), 1);
  std::uint64_t now = 0;
  v.step(now);
  dji::GimbalSpeed down;
  down.pitch_ddeg_s = -100;  // -10 deg/s
  down.yaw_ddeg_s = 500;     // ignored: yaw locked to the nose
  for (int i = 0; i < 1000; ++i) {
    if (i % 100 == 0) v.apply_gimbal_speed(down, now);
    now += 1000;
    v.step(now);
  }
  EXPECT_NEAR(v.state().gimbal_pitch_deg, -10.0, 0.05);
  EXPECT_EQ(v.gimbal().yaw_rad, 0.0);
  EXPECT_NEAR(v.state().gimbal_yaw_deg, 90.0, 1e-9);  // nose east = 90 deg clockwise from north
  // Far past the lower limit: stops at -90.
  down.pitch_ddeg_s = -1000;
  for (int i = 0; i < 3000; ++i) {
    if (i % 100 == 0) v.apply_gimbal_speed(down, now);
    now += 1000;
    v.step(now);
  }
  EXPECT_NEAR(v.state().gimbal_pitch_deg, -90.0, 1e-9);
  // Up at 300 deg/s: limited to 120 deg/s, and stops at +30.
  dji::GimbalSpeed up;
  up.pitch_ddeg_s = 3000;
  for (int i = 0; i < 500; ++i) {
    if (i % 100 == 0) v.apply_gimbal_speed(up, now);
    now += 1000;
    v.step(now);
  }
  EXPECT_NEAR(v.state().gimbal_pitch_deg, -90.0 + 60.0, 0.05);
  for (int i = 0; i < 1500; ++i) {
    if (i % 100 == 0) v.apply_gimbal_speed(up, now);
    now += 1000;
    v.step(now);
  }
  EXPECT_NEAR(v.state().gimbal_pitch_deg, 30.0, 1e-9);
  // A single rate command is not repeated: the gimbal stops after 500 ms.
  dji::GimbalSpeed once;
  once.pitch_ddeg_s = -200;
  v.apply_gimbal_speed(once, now);
  for (int i = 0; i < 2000; ++i) {
    now += 1000;
    v.step(now);
  }
  EXPECT_NEAR(v.state().gimbal_pitch_deg, 30.0 - 10.0, 0.1);
}

TEST(DroneVehicle, SCL_004_GimbalAngleAbsoluteAndRelative) {
  DroneVehicle v(calm(), GimbalParams{}, pose(0, 0, 4, 0, -10.0 * kDeg), 1);
  EXPECT_NEAR(v.state().gimbal_pitch_deg, -10.0, 1e-9);
  std::uint64_t now = 0;
  v.step(now);
  // With no command the start pitch holds.
  for (int i = 0; i < 500; ++i) v.step(now += 1000);
  EXPECT_NEAR(v.state().gimbal_pitch_deg, -10.0, 1e-9);
  dji::GimbalAngle g;
  g.pitch_ddeg = -400;
  g.yaw_ddeg = 900;  // ignored
  g.mode = dji::GimbalAngle::kModeAbsolute;
  v.apply_gimbal_angle(g, now);
  for (int i = 0; i < 100; ++i) v.step(now += 1000);
  EXPECT_NEAR(v.state().gimbal_pitch_deg, -22.0, 0.05);  // on its way at 120 deg/s
  for (int i = 0; i < 900; ++i) v.step(now += 1000);
  EXPECT_NEAR(v.state().gimbal_pitch_deg, -40.0, 1e-9);
  EXPECT_EQ(v.gimbal().yaw_rad, 0.0);
  g.mode = 0;  // relative
  g.pitch_ddeg = 150;
  v.apply_gimbal_angle(g, now);
  for (int i = 0; i < 1000; ++i) v.step(now += 1000);
  EXPECT_NEAR(v.state().gimbal_pitch_deg, -25.0, 1e-9);
}

TEST(DroneVehicle, SCL_005_BatteryDrainsToTwentyPercentInTwentyMinutes) {
  DroneVehicle v(calm(), GimbalParams{}, pose(0, 0, 4, 0, 0), 1);
  EXPECT_EQ(v.state().battery_percent, 100);
  std::uint64_t now = 0;
  v.step(now);
  v.step(now += 600000000ull);  // 10 min in one call (60,000 sub-steps of 10 ms)
  EXPECT_EQ(v.state().battery_percent, 60);
  v.step(now += 600000000ull);
  EXPECT_EQ(v.state().battery_percent, 20);
  v.set_battery_percent(15);
  EXPECT_EQ(v.state().battery_percent, 15);
  v.step(now += 60000000ull);  // one more minute: -4%
  EXPECT_EQ(v.state().battery_percent, 11);
}

TEST(DroneVehicle, SCL_006_StepClockAndCameraPoseFollows) {
  const CameraPose start = pose(3, -4, 5, -2.0, -15.0 * kDeg);
  DroneVehicle a(calm(), GimbalParams{}, start, 9);
  DroneVehicle b(calm(), GimbalParams{}, start, 9);
  // The first step only sets the clock, however large now_us is.
  a.step(5000000);
  b.step(5000000);
  EXPECT_EQ(a.drone().time_s, 0.0);
  CameraPose c = a.camera_pose();
  EXPECT_EQ(c.position_m, start.position_m);
  EXPECT_NEAR(c.yaw_rad, -2.0, 1e-12);
  EXPECT_NEAR(c.pitch_rad, -15.0 * kDeg, 1e-12);
  const auto sp = setpoint(0x48, 1.0f, 2.0f, -0.5f, -45.0f);
  a.apply_setpoint(sp, 5000000);
  b.apply_setpoint(sp, 5000000);
  dji::GimbalSpeed gs;
  gs.pitch_ddeg_s = 50;
  a.apply_gimbal_speed(gs, 5000000);
  b.apply_gimbal_speed(gs, 5000000);
  // One 300 ms call equals thirty 10 ms calls (both are 10 ms sub-steps).
  a.step(5300000);
  for (std::uint64_t t = 5010000; t <= 5300000; t += 10000) b.step(t);
  EXPECT_NEAR(a.drone().time_s, 0.3, 1e-12);
  EXPECT_NEAR((a.drone().position_m - b.drone().position_m).norm(), 0.0, 1e-12);
  EXPECT_NEAR(a.drone().yaw_rad, b.drone().yaw_rad, 1e-12);
  c = a.camera_pose();
  EXPECT_EQ(c.position_m, a.drone().position_m);
  EXPECT_EQ(c.yaw_rad, a.drone().yaw_rad);
  EXPECT_EQ(c.pitch_rad, a.gimbal().pitch_rad);
  EXPECT_EQ(c.roll_rad, 0.0);
  EXPECT_NEAR(c.pitch_rad, -15.0 * kDeg + 0.3 * 5.0 * kDeg, 1e-9);
  EXPECT_GT(c.yaw_rad, -2.0);  // -45 deg/s DJI = counter-clockwise
  // Gusts: the default model is deterministic from the seed and differs between seeds.
  DroneVehicle g1(DroneParams{}, GimbalParams{}, start, 1), g2(DroneParams{}, GimbalParams{}, start, 1),
      g3(DroneParams{}, GimbalParams{}, start, 2);
  for (std::uint64_t t = 0; t <= 3000000; t += 1000) g1.step(t), g2.step(t), g3.step(t);
  EXPECT_EQ(g1.drone().position_m, g2.drone().position_m);
  EXPECT_NE(g1.drone().position_m, g3.drone().position_m);
}
