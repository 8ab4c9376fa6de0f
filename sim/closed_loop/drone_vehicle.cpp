#include "sim/closed_loop/drone_vehicle.hpp"

#include <algorithm>
#include <cmath>

namespace imitfilm::sim {

namespace {
constexpr double kRadToDeg = 180.0 / kPi;

DroneState initial_drone(const CameraPose& start) {
  DroneState s;
  s.position_m = start.position_m;
  s.yaw_rad = wrap_angle(start.yaw_rad);
  return s;
}

GimbalState initial_gimbal(const CameraPose& start) {
  GimbalState g;
  g.pitch_rad = start.pitch_rad;
  return g;
}

DjiSetpoint hover() { return DjiSetpoint{kFlagVelocityGround, 0.0f, 0.0f, 0.0f, 0.0f}; }
}  // namespace

DroneVehicle::DroneVehicle(const DroneParams& drone, const GimbalParams& gimbal, const CameraPose& start,
                           std::uint64_t seed)
    : drone_(drone, initial_drone(start), seed), gimbal_(gimbal, initial_gimbal(start)), setpoint_(hover()) {
  // Hold the start pitch until the runtime commands the gimbal.
  gimbal_cmd_.mode = GimbalMode::kAngle;
  gimbal_cmd_.pitch = start.pitch_rad * kRadToDeg;
}

void DroneVehicle::apply_setpoint(const hal::dji::Setpoint& sp, std::uint64_t now_us) {
  const bool supported = sp.flag == kFlagVelocityGround || sp.flag == kFlagVelocityBody;
  const bool finite = std::isfinite(sp.x) && std::isfinite(sp.y) && std::isfinite(sp.z) && std::isfinite(sp.yaw);
  if (supported && finite) {
    setpoint_ = DjiSetpoint{sp.flag, sp.x, sp.y, sp.z, sp.yaw};
  } else {
    // Position, angle or thrust modes are not what the runtime flies: answer with a hover, as an
    // FC that drops the packet would brake.
    setpoint_ = hover();
    ++unsupported_setpoints_;
  }
  setpoint_us_ = now_us;
  setpoint_live_ = true;
}

void DroneVehicle::apply_gimbal_angle(const hal::dji::GimbalAngle& g, std::uint64_t) {
  const bool absolute = (g.mode & hal::dji::GimbalAngle::kModeAbsolute) != 0;
  const double pitch_deg = g.pitch_ddeg * 0.1;
  gimbal_cmd_.mode = GimbalMode::kAngle;
  gimbal_cmd_.pitch = absolute ? pitch_deg : gimbal_.state().pitch_rad * kRadToDeg + pitch_deg;
  gimbal_cmd_.roll = 0.0;  // the renderer's camera never rolls
  gimbal_cmd_.yaw = 0.0;   // locked to the nose
  gimbal_rate_live_ = false;
}

void DroneVehicle::apply_gimbal_speed(const hal::dji::GimbalSpeed& g, std::uint64_t now_us) {
  gimbal_cmd_.mode = GimbalMode::kRate;
  gimbal_cmd_.pitch = g.pitch_ddeg_s * 0.1;
  gimbal_cmd_.roll = 0.0;
  gimbal_cmd_.yaw = 0.0;
  gimbal_rate_us_ = now_us;
  gimbal_rate_live_ = true;
}

void DroneVehicle::sub_step(double dt_s, std::uint64_t at_us) {
  // A command stamped later than this sub-step (it arrived in the same FC step) is fresh.
  if (setpoint_live_ && at_us > setpoint_us_ && at_us - setpoint_us_ > kHoldAfterUs) {
    setpoint_ = hover();
    setpoint_live_ = false;
    ++stale_holds_;
  }
  if (gimbal_rate_live_ && at_us > gimbal_rate_us_ && at_us - gimbal_rate_us_ > kHoldAfterUs) {
    gimbal_cmd_ = GimbalCommand{GimbalMode::kRate, 0.0, 0.0, 0.0};
    gimbal_rate_live_ = false;
  }
  drone_.step(dt_s, setpoint_);
  gimbal_.step(dt_s, gimbal_cmd_);
  battery_percent_ = std::max(0.0, battery_percent_ - kBatteryDrainPercentPerS * dt_s);
}

void DroneVehicle::step(std::uint64_t now_us) {
  if (!started_) {
    started_ = true;
    now_us_ = now_us;
    return;
  }
  if (now_us <= now_us_) return;
  const std::uint64_t span_us = now_us - now_us_;
  const std::uint64_t n = (span_us + kMaxSubStepUs - 1) / kMaxSubStepUs;
  const double dt_s = static_cast<double>(span_us) * 1e-6 / static_cast<double>(n);
  for (std::uint64_t k = 1; k <= n; ++k) sub_step(dt_s, now_us_ + span_us * k / n);
  now_us_ = now_us;
}

fc::VehicleState DroneVehicle::state() const {
  const DroneState& d = drone_.state();
  fc::VehicleState s;
  s.north_m = d.position_m.y();
  s.east_m = d.position_m.x();
  s.up_m = d.position_m.z();
  s.v_north_m_s = d.velocity_m_s.y();
  s.v_east_m_s = d.velocity_m_s.x();
  s.v_up_m_s = d.velocity_m_s.z();
  s.yaw_rad = wrap_angle(kPi / 2 - d.yaw_rad);  // heading clockwise from north
  s.yaw_rate_rad_s = -d.yaw_rate_rad_s;
  s.gimbal_pitch_deg = gimbal_.state().pitch_rad * kRadToDeg;
  s.gimbal_roll_deg = 0.0;
  s.gimbal_yaw_deg = s.yaw_rad * kRadToDeg;  // locked to the nose: the gimbal points where the aircraft does
  s.battery_percent = static_cast<std::uint8_t>(std::clamp(std::round(battery_percent_), 0.0, 100.0));
  s.in_air = true;
  return s;
}

CameraPose DroneVehicle::camera_pose() const {
  CameraPose p;
  p.position_m = drone_.state().position_m;
  p.yaw_rad = drone_.state().yaw_rad;  // gimbal yaw relative to the nose is held at 0
  p.pitch_rad = gimbal_.state().pitch_rad;
  p.roll_rad = 0.0;
  return p;
}

void DroneVehicle::set_battery_percent(std::uint8_t percent) {
  battery_percent_ = std::min(100.0, static_cast<double>(percent));
}

}  // namespace imitfilm::sim
