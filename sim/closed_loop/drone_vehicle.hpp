#pragma once
// DroneVehicle: the M100 dynamics model (sim/drone DroneModel + GimbalModel) behind the simulated
// flight controller's Vehicle interface, so a closed-loop flight through the real OSDK link flies
// the real response (lag, acceleration limits, gusts) instead of KinematicVehicle.
// Frames (sim/README.md): the models keep the world ENU state (x east, y north, z up, yaw CCW from
// east); state() reports the FC convention (north, east, up; heading clockwise from north).
// The gimbal yaw stays locked to the nose whatever the command says: the runtime steers the
// camera's yaw with the aircraft (SCL-004). Host only, single-threaded, deterministic from the seed.

#include <cstdint>

#include "sim/drone/drone_model.hpp"
#include "sim/drone/gimbal_model.hpp"
#include "sim/flight_controller/vehicle.hpp"
#include "sim/geometry/camera.hpp"

namespace imitfilm::sim {

class DroneVehicle final : public fc::Vehicle {
 public:
  // A velocity setpoint older than this makes the aircraft hover (the M100 brakes when commands
  // stop); a gimbal rate command older than this stops the gimbal (DJI's speed command must be
  // repeated too).
  static constexpr std::uint64_t kHoldAfterUs = 500000;
  // The models advance in sub-steps of at most this much (DroneModel takes at most 0.1 s).
  static constexpr std::uint64_t kMaxSubStepUs = 10000;
  // Battery: 100% at the start, 20% after 20 minutes of flight, linear (SCL-005).
  static constexpr double kBatteryDrainPercentPerS = 80.0 / 1200.0;

  // start: world ENU camera pose (position, yaw CCW from east, pitch = gimbal pitch, positive up).
  DroneVehicle(const DroneParams& drone, const GimbalParams& gimbal, const CameraPose& start, std::uint64_t seed);

  void apply_setpoint(const hal::dji::Setpoint& sp, std::uint64_t now_us) override;
  void apply_gimbal_angle(const hal::dji::GimbalAngle& g, std::uint64_t now_us) override;
  void apply_gimbal_speed(const hal::dji::GimbalSpeed& g, std::uint64_t now_us) override;
  void step(std::uint64_t now_us) override;
  fc::VehicleState state() const override;

  // World ENU camera pose: the drone's position and yaw (gimbal locked to the nose), gimbal pitch.
  CameraPose camera_pose() const;
  const DroneState& drone() const { return drone_.state(); }
  const GimbalState& gimbal() const { return gimbal_.state(); }
  // Fault injection: the battery reads `percent` from now on and keeps draining from there.
  void set_battery_percent(std::uint8_t percent);
  // Setpoints answered by hovering: unsupported flags or non-finite values (each such setpoint)
  // plus command timeouts (each time the held setpoint went stale).
  std::uint64_t hover_fallbacks() const { return unsupported_setpoints_ + stale_holds_; }
  std::uint64_t unsupported_setpoints() const { return unsupported_setpoints_; }
  std::uint64_t stale_holds() const { return stale_holds_; }
  // Setpoint being flown now (a hover setpoint after a fallback).
  const DjiSetpoint& held_setpoint() const { return setpoint_; }

 private:
  void sub_step(double dt_s, std::uint64_t at_us);

  DroneModel drone_;
  GimbalModel gimbal_;
  DjiSetpoint setpoint_{};  // zero 0x48: hover
  GimbalCommand gimbal_cmd_{};
  std::uint64_t setpoint_us_ = 0;
  std::uint64_t gimbal_rate_us_ = 0;
  bool setpoint_live_ = false;
  bool gimbal_rate_live_ = false;
  std::uint64_t now_us_ = 0;
  bool started_ = false;
  double battery_percent_ = 100.0;
  std::uint64_t unsupported_setpoints_ = 0;
  std::uint64_t stale_holds_ = 0;
};

}  // namespace imitfilm::sim
