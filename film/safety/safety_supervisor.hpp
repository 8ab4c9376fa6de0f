#pragma once
// The safety supervisor (DESIGN.md section 7): the last gate before any setpoint leaves the
// runtime. Whatever the networks, the estimator or the tracking controller produce — NaN, infinity,
// nonsense — what comes out of step() is finite and inside the board's limits, and the mission's
// state follows the fault rules below. Pure logic: no I/O, no clock; time comes in with the inputs.
//
// States:
//   kActive   filming: the commanded setpoint, limited
//   kHover    subject lost for 1 s: zero velocity; the wanted yaw and gimbal rates pass (limited),
//             so the camera can turn to where the subject should be and find it again (the
//             planner's reacquire rule, film/app/shot_planner.hpp); back to kActive when seen again
//   kSilent   telemetry silent for 200 ms: nothing is commanded (send = false)
//   kHold     telemetry came back after silence: hover until the operator resumes
//   kEnded    the shot is over (subject lost 5 s, authority lost, RC out of F mode, battery low,
//             two missed vision deadlines in a row, or the operator ended it): hover, then release

#include <cstdint>

#include "film/geometry.hpp"
#include "rt/time.hpp"

namespace imitfilm::film {

struct SafetyLimits {
  double geofence_radius_m = 100.0;
  double min_altitude_m = 2.0;
  double max_altitude_m = 60.0;
  double min_subject_distance_m = 3.0;
  double min_clearance_over_head_m = 2.0;  // when horizontally within min_subject_distance_m
  double max_horizontal_speed_m_s = 8.0;
  double max_vertical_speed_m_s = 3.0;
  double max_yaw_rate_rad_s = 1.5707963267948966;  // 90 deg/s
  double max_gimbal_pitch_rate_rad_s = 1.5707963267948966;
  double min_gimbal_pitch_rad = -1.5707963267948966;  // straight down
  double max_gimbal_pitch_rad = 0.5235987755982988;   // 30 deg up
  rt::TimeNs subject_lost_hover_ns = 1 * rt::kNsPerS;
  rt::TimeNs subject_lost_end_ns = 5 * rt::kNsPerS;
  rt::TimeNs telemetry_silence_ns = 200 * rt::kNsPerMs;
  double min_battery_percent = 20.0;
  std::uint32_t max_consecutive_vision_misses = 2;
  double control_period_s = 0.02;  // the supervisor's rate: how far one setpoint can move the drone
};

// Refuses limits that make no sense (negative, inverted, zero period); returns nullptr when valid,
// else what is wrong.
const char* validate(const SafetyLimits& limits);

enum class SafetyState : std::uint8_t { kActive, kHover, kSilent, kHold, kEnded };
const char* to_string(SafetyState s);

// Why the state changed (the event the flight log records).
enum class SafetyReason : std::uint8_t {
  kNone,
  kSubjectLost,
  kSubjectLostTooLong,
  kSubjectFound,
  kTelemetrySilent,
  kTelemetryBack,
  kAuthorityLost,
  kRcNotInFMode,
  kBatteryLow,
  kVisionDeadlinesMissed,
  kOperatorEnd,
  kOperatorResume,
};
const char* to_string(SafetyReason r);

struct SafetyInputs {
  rt::TimeNs now_ns = 0;
  rt::TimeNs last_telemetry_ns = 0;  // when the last telemetry push arrived
  Vec3 position_m{};                 // drone, world frame (home = origin)
  Vec3 velocity_m_s{};
  double yaw_rad = 0.0;
  double gimbal_pitch_rad = 0.0;
  bool subject_visible = false;
  rt::TimeNs subject_last_seen_ns = 0;
  Vec3 subject_position_m{};         // feet of the subject, world frame (valid once seen)
  double subject_height_m = 1.75;
  bool have_authority = true;
  bool rc_in_f_mode = true;
  double battery_percent = 100.0;
  std::uint32_t consecutive_vision_misses = 0;
  bool operator_end = false;
  bool operator_resume = false;
};

struct Setpoint {
  double vx_m_s = 0.0;  // world frame (East)
  double vy_m_s = 0.0;  // world frame (North)
  double vz_m_s = 0.0;  // up
  double yaw_rate_rad_s = 0.0;  // counter-clockwise seen from above
  double gimbal_pitch_rate_rad_s = 0.0;
};

struct SafeCommand {
  SafetyState state = SafetyState::kActive;
  bool send = true;           // false: command nothing (telemetry silent)
  Setpoint setpoint{};        // always finite and within the limits
  SafetyReason reason = SafetyReason::kNone;  // set on the step where the state changed
  std::uint32_t limited = 0;  // bit set of the limits that acted on this step (see kLimit*)
};

inline constexpr std::uint32_t kLimitNonFinite = 1u << 0;
inline constexpr std::uint32_t kLimitSpeed = 1u << 1;
inline constexpr std::uint32_t kLimitVertical = 1u << 2;
inline constexpr std::uint32_t kLimitYawRate = 1u << 3;
inline constexpr std::uint32_t kLimitGeofence = 1u << 4;
inline constexpr std::uint32_t kLimitAltitude = 1u << 5;
inline constexpr std::uint32_t kLimitSubjectDistance = 1u << 6;
inline constexpr std::uint32_t kLimitOverhead = 1u << 7;
inline constexpr std::uint32_t kLimitGimbal = 1u << 8;

class SafetySupervisor {
 public:
  // `limits` must pass validate().
  explicit SafetySupervisor(const SafetyLimits& limits) : limits_(limits) {}
  SafeCommand step(const SafetyInputs& in, const Setpoint& wanted);
  SafetyState state() const { return state_; }
  const SafetyLimits& limits() const { return limits_; }
  void reset() { state_ = SafetyState::kActive; }

 private:
  void transition(SafetyState to, SafetyReason why, SafeCommand& out);
  Setpoint limit(const SafetyInputs& in, const Setpoint& wanted, std::uint32_t& limited) const;

  SafetyLimits limits_;
  SafetyState state_ = SafetyState::kActive;
};

}  // namespace imitfilm::film
