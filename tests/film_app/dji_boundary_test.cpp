// FAPP-010..FAPP-012: the frame and unit conversions at the DJI link boundary (film/app/film_app.hpp):
// DJI ground frame x North, y East, z up, heading and yaw rate clockwise in degrees; the pipeline's
// ENU frame, yaw counter-clockwise from East in radians.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "film/app/film_app.hpp"
#include "hal/dji/messages.hpp"

namespace imitfilm::film::app {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

double angle_diff(double a, double b) {
  double d = std::fmod(a - b, 2.0 * kPi);
  if (d > kPi) d -= 2.0 * kPi;
  if (d < -kPi) d += 2.0 * kPi;
  return d;
}

struct Quat {
  double w, x, y, z;
};
Quat mul(Quat a, Quat b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
// NED -> body attitude of heading psi (clockwise from North), pitch theta, roll phi (ZYX order).
Quat attitude(double psi, double theta, double phi) {
  const Quat qz{std::cos(psi / 2), 0, 0, std::sin(psi / 2)};
  const Quat qy{std::cos(theta / 2), 0, std::sin(theta / 2), 0};
  const Quat qx{std::cos(phi / 2), std::sin(phi / 2), 0, 0};
  return mul(mul(qz, qy), qx);
}
double enu_yaw(Quat q) {
  return enu_yaw_from_dji_quaternion(static_cast<float>(q.w), static_cast<float>(q.x), static_cast<float>(q.y),
                                     static_cast<float>(q.z));
}

TEST(DjiBoundary, FAPP010_CompassHeadingsMapToEnuYaw) {
  // North-facing: ENU yaw +pi/2 (towards +y); East: 0; South: -pi/2; West: +-pi.
  EXPECT_NEAR(enu_yaw(attitude(0.0, 0, 0)), kPi / 2, 1e-6);
  EXPECT_NEAR(enu_yaw(attitude(kPi / 2, 0, 0)), 0.0, 1e-6);
  EXPECT_NEAR(enu_yaw(attitude(kPi, 0, 0)), -kPi / 2, 1e-6);
  EXPECT_NEAR(std::fabs(enu_yaw(attitude(3 * kPi / 2, 0, 0))), kPi, 1e-6);
  EXPECT_NEAR(std::fabs(enu_yaw(attitude(-kPi / 2, 0, 0))), kPi, 1e-6);
  // The identity quaternion, exactly as the wire carries it.
  EXPECT_NEAR(enu_yaw_from_dji_quaternion(1.0f, 0.0f, 0.0f, 0.0f), kPi / 2, 1e-12);
}

TEST(DjiBoundary, FAPP010_ArbitraryHeadingsWithPitchAndRollAndBothQuaternionSigns) {
  for (int i = 0; i <= 720; ++i) {
    const double psi = -2 * kPi + i * (4 * kPi / 720);
    const double expected = std::remainder(kPi / 2 - psi, 2 * kPi);
    const double theta = 0.3 * std::sin(i * 0.7), phi = -0.25 * std::cos(i * 1.3);
    for (const Quat& q : {attitude(psi, 0, 0), attitude(psi, theta, phi)}) {
      const double y = enu_yaw(q);
      ASSERT_LE(std::fabs(y), kPi + 1e-12) << psi;
      ASSERT_NEAR(angle_diff(y, expected), 0.0, 2e-6) << "heading " << psi / kDeg << " deg";
      const double yn = enu_yaw(Quat{-q.w, -q.x, -q.y, -q.z});  // the same rotation
      ASSERT_NEAR(angle_diff(yn, expected), 0.0, 2e-6) << "negated quaternion, heading " << psi / kDeg;
    }
  }
}

TEST(DjiBoundary, FAPP011_SetpointMapsEnuToDjiNorthEastAndClockwiseDegrees) {
  Setpoint s;
  s.vx_m_s = 1.5;   // East
  s.vy_m_s = -2.25;  // South
  s.vz_m_s = -0.75;  // down
  s.yaw_rate_rad_s = 0.5;  // counter-clockwise
  s.gimbal_pitch_rate_rad_s = 0.3;  // not part of the setpoint
  const hal::dji::Setpoint d = to_dji_setpoint(s);
  EXPECT_EQ(d.flag, 0x48);
  EXPECT_EQ(d.flag, hal::dji::setpoint_flag::kVelocityYawRate);
  EXPECT_FLOAT_EQ(d.x, -2.25f);  // North
  EXPECT_FLOAT_EQ(d.y, 1.5f);    // East
  EXPECT_FLOAT_EQ(d.z, -0.75f);  // up stays up (DJI's vertical velocity is positive up)
  EXPECT_NEAR(d.yaw, -0.5 / kDeg, 1e-4);
  // The supervisor's yaw rate limit, 90 deg/s each way.
  s.yaw_rate_rad_s = kPi / 2;
  EXPECT_NEAR(to_dji_setpoint(s).yaw, -90.0, 1e-4);
  s.yaw_rate_rad_s = -kPi / 2;
  EXPECT_NEAR(to_dji_setpoint(s).yaw, 90.0, 1e-4);
  s = Setpoint{};
  const hal::dji::Setpoint z = to_dji_setpoint(s);
  EXPECT_EQ(z.x, 0.0f);
  EXPECT_EQ(z.y, 0.0f);
  EXPECT_EQ(z.z, 0.0f);
  EXPECT_EQ(z.yaw, 0.0f);
  // An East-bound drone turning right flies along DJI +y and yaws positively.
  s.vx_m_s = 3.0;
  s.yaw_rate_rad_s = -0.1;
  const hal::dji::Setpoint e = to_dji_setpoint(s);
  EXPECT_EQ(e.x, 0.0f);
  EXPECT_EQ(e.y, 3.0f);
  EXPECT_GT(e.yaw, 0.0f);
  // Encodes to a valid 0x01/0x03 payload that decodes to the same fields.
  std::uint8_t buf[hal::dji::Setpoint::kSize];
  std::size_t n = 0;
  ASSERT_EQ(hal::dji::encode(e, buf, sizeof buf, n), hal::dji::Status::kOk);
  hal::dji::Setpoint back;
  ASSERT_EQ(hal::dji::decode(buf, n, back), hal::dji::Status::kOk);
  EXPECT_EQ(back.flag, 0x48);
  EXPECT_EQ(back.y, 3.0f);
}

TEST(DjiBoundary, FAPP012_GimbalSpeedRoundsToTenthsOfADegreeAndSaturates) {
  auto pitch = [](double deg_s) { return to_dji_gimbal_speed(deg_s * kDeg).pitch_ddeg_s; };
  EXPECT_EQ(pitch(0.0), 0);
  EXPECT_EQ(pitch(1.0), 10);
  EXPECT_EQ(pitch(-1.0), -10);
  EXPECT_EQ(pitch(0.123), 1);   // 1.23 -> 1
  EXPECT_EQ(pitch(0.17), 2);    // 1.7 -> 2 (to nearest, not truncated)
  EXPECT_EQ(pitch(-0.17), -2);  // symmetric
  EXPECT_EQ(pitch(-0.12), -1);
  EXPECT_EQ(pitch(0.04), 0);
  EXPECT_EQ(pitch(90.0), 900);   // the supervisor's gimbal rate limit
  EXPECT_EQ(pitch(-90.0), -900);
  EXPECT_EQ(pitch(12.34), 123);
  // Saturation instead of integer overflow.
  EXPECT_EQ(pitch(3276.7), 32000);
  EXPECT_EQ(pitch(1e6), 32000);
  EXPECT_EQ(pitch(-1e6), -32000);
  EXPECT_EQ(to_dji_gimbal_speed(std::numeric_limits<double>::infinity()).pitch_ddeg_s, 32000);
  EXPECT_EQ(to_dji_gimbal_speed(-std::numeric_limits<double>::infinity()).pitch_ddeg_s, -32000);
  const hal::dji::GimbalSpeed g = to_dji_gimbal_speed(0.5);
  EXPECT_EQ(g.yaw_ddeg_s, 0);
  EXPECT_EQ(g.roll_ddeg_s, 0);
  EXPECT_EQ(g.flag, hal::dji::GimbalSpeed::kTakeControl);
  // Monotonic over the whole range the supervisor lets out.
  std::int16_t last = pitch(-90.0);
  for (int i = -900; i <= 900; ++i) {
    const std::int16_t p = pitch(i * 0.1 + 0.01);
    ASSERT_GE(p, last) << i;
    ASSERT_LE(std::abs(p - i), 1) << i;
    last = p;
  }
}

// A NaN rate (the supervisor never lets one out, but this is the last function before the wire)
// must not reach the int16 conversion: converting NaN to an integer is undefined behaviour. The
// pinned answer is "no motion" (link_tasks.cpp's ddeg maps NaN to 0 before the conversion).
TEST(DjiBoundary, FAPP012_NanGimbalRateCommandsNoMotion) {
  EXPECT_EQ(to_dji_gimbal_speed(std::numeric_limits<double>::quiet_NaN()).pitch_ddeg_s, 0);
}

}  // namespace
}  // namespace imitfilm::film::app
