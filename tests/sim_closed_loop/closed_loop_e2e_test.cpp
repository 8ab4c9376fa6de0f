// Closed loop through the real protocol: SimFlightController flying a DroneVehicle on a
// pseudo-terminal, the flight core's hal::dji::DjiLink on the other end (as in
// tests/hal_dji/fc_e2e_test.cpp): activation, authority, 2 s of virtual time of 50 Hz 0x48
// setpoints; the drone moves the commanded way and the decoded telemetry matches it. SCL-007.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hal/dji/link.hpp"
#include "hal/dji/messages.hpp"
#include "sim/closed_loop/drone_vehicle.hpp"
#include "sim/flight_controller/sim_fc.hpp"
#include "tests/hal_dji/pty_fc_rig.hpp"

namespace dji = imitfilm::hal::dji;
namespace fc = imitfilm::sim::fc;
using namespace imitfilm::sim;

namespace {

constexpr double kEarthRadiusM = 6378137.0;  // what the simulated FC uses for latitude / longitude

CameraPose start_pose() {
  CameraPose p;
  p.position_m = Vec3(5.0, -3.0, 4.0);
  p.yaw_rad = 0.3;  // ENU: 0.3 rad counter-clockwise from east
  p.pitch_rad = -0.2;
  return p;
}

using Rig = imitfilm::tests::PtyFcRig<DroneVehicle>;

}  // namespace

TEST(ClosedLoopProtocol, SCL_007_SetpointsOverThePtyFlyTheDroneModel) {
  Rig rig{"scl-e2e", DroneParams{}, GimbalParams{}, start_pose(), 3};
  ASSERT_TRUE(rig.sim.open(rig.path)) << rig.sim.error();
  rig.step();
  ASSERT_TRUE(rig.serial.is_open()) << rig.serial.last_error_text();
  dji::ActivateRequest act;
  act.app_id = 1234567;
  EXPECT_EQ(rig.request_ack(act), static_cast<std::uint16_t>(dji::ActivateResult::kSuccess));
  dji::BroadcastRates rates;
  for (auto& r : rates.rate) r = dji::RateCode::k100Hz;
  EXPECT_EQ(rig.request_ack(rates), 0);
  EXPECT_EQ(rig.request_ack(dji::AuthorityRequest{}), static_cast<std::uint16_t>(dji::AuthorityResult::kObtained));
  ASSERT_TRUE(rig.sim.has_authority());

  const Vec3 p0 = rig.vehicle.drone().position_m;
  const double yaw0 = rig.vehicle.drone().yaw_rad;
  const std::uint64_t applied0 = rig.sim.stats().setpoints_applied;
  for (int ms = 0; ms < 2000; ++ms) {
    if (ms % 20 == 0) {
      dji::Setpoint sp;
      sp.flag = dji::setpoint_flag::kVelocityYawRate;  // 0x48: ground frame
      sp.x = 2.0f;    // north
      sp.y = 1.0f;    // east
      sp.z = 0.5f;    // up
      sp.yaw = 20.0f;  // deg/s clockwise
      ASSERT_EQ(rig.link.send(sp), dji::Status::kOk);
      rig.sent();
    }
    rig.step();
  }
  EXPECT_EQ(rig.sim.stats().setpoints_applied - applied0, 100u);
  EXPECT_EQ(rig.vehicle.hover_fallbacks(), 0u);
  const Vec3 d = rig.vehicle.drone().position_m - p0;
  std::printf("2 s of 0x48 (2 N, 1 E, 0.5 U m/s, 20 deg/s cw): moved east %.3f north %.3f up %.3f m, yaw %.2f deg\n",
              d.x(), d.y(), d.z(), (rig.vehicle.drone().yaw_rad - yaw0) * 180.0 / kPi);
  // First-order lag (tau 0.5 s, 4 m/s^2) plus gusts: about 1.5 s worth of the commanded speed.
  EXPECT_GT(d.y(), 2.0);
  EXPECT_LT(d.y(), 4.0);
  EXPECT_GT(d.x(), 1.0);
  EXPECT_LT(d.x(), 2.0);
  EXPECT_GT(d.z(), 0.4);
  EXPECT_LT(d.z(), 1.0);
  EXPECT_LT(rig.vehicle.drone().yaw_rad, yaw0 - 25.0 * kPi / 180.0);  // clockwise: ENU yaw decreases

  // The telemetry the runtime decoded (pushed at most 10 ms ago) matches the vehicle.
  const dji::Telemetry& t = rig.link.telemetry();
  const fc::VehicleState s = rig.vehicle.state();
  const fc::SimFcConfig home;
  const double north = (t.latitude_rad - home.home_latitude_rad) * kEarthRadiusM;
  const double east = (t.longitude_rad - home.home_longitude_rad) * kEarthRadiusM * std::cos(home.home_latitude_rad);
  EXPECT_NEAR(north, rig.vehicle.drone().position_m.y(), 0.05);
  EXPECT_NEAR(east, rig.vehicle.drone().position_m.x(), 0.05);
  EXPECT_NEAR(t.height_m, rig.vehicle.drone().position_m.z(), 0.02);
  EXPECT_NEAR(t.velocity_m_s.x, s.v_north_m_s, 0.1);
  EXPECT_NEAR(t.velocity_m_s.y, s.v_east_m_s, 0.1);
  EXPECT_GT(t.velocity_m_s.x, 1.5f);
  const double heading = 2.0 * std::atan2(static_cast<double>(t.q3), static_cast<double>(t.q0));
  EXPECT_NEAR(wrap_angle(heading - s.yaw_rad), 0.0, 0.01);
  EXPECT_NEAR(wrap_angle(heading - (kPi / 2 - rig.vehicle.drone().yaw_rad)), 0.0, 0.01);
  EXPECT_NEAR(t.gimbal_pitch_deg, -0.2 * 180.0 / kPi, 0.01);
  EXPECT_NEAR(t.gimbal_yaw_deg, heading * 180.0 / kPi, 1.0);
  EXPECT_EQ(t.battery_percent, 100);

  // Setpoints stop: the drone brakes to a hover (what is left is the gusts' push, about
  // sigma x tau = 0.3 m/s standard deviation).
  for (int ms = 0; ms < 4000; ++ms) rig.step();
  EXPECT_EQ(rig.vehicle.stale_holds(), 1u);
  EXPECT_EQ(rig.vehicle.held_setpoint().x, 0.0f);
  EXPECT_LT(std::hypot(rig.link.telemetry().velocity_m_s.x, rig.link.telemetry().velocity_m_s.y), 1.2f);
  rig.sim.disconnect();
}
