#include "film/safety/safety_supervisor.hpp"

namespace imitfilm::film {

namespace {
double clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }
double finite_or_zero(double v, std::uint32_t& limited) {
  if (finite(v)) return v;
  limited |= kLimitNonFinite;
  return 0.0;
}
// How far ahead the position limits look: one second of flight, the M100's rough braking time at
// full speed, and never less than one control period.
constexpr double kLookahead_s = 1.0;
}  // namespace

const char* validate(const SafetyLimits& l) {
  if (!(l.geofence_radius_m > 0)) return "geofence radius must be positive";
  if (!(l.min_altitude_m >= 0) || !(l.max_altitude_m > l.min_altitude_m)) return "altitude limits must satisfy 0 <= min < max";
  if (!(l.min_subject_distance_m > 0)) return "minimum subject distance must be positive";
  if (!(l.min_clearance_over_head_m >= 0)) return "overhead clearance must not be negative";
  if (!(l.max_horizontal_speed_m_s > 0) || !(l.max_vertical_speed_m_s > 0) || !(l.max_yaw_rate_rad_s > 0)) {
    return "speed and yaw-rate limits must be positive";
  }
  if (!(l.max_gimbal_pitch_rad > l.min_gimbal_pitch_rad)) return "gimbal pitch limits are inverted";
  if (l.subject_lost_hover_ns <= 0 || l.subject_lost_end_ns <= l.subject_lost_hover_ns) {
    return "subject-lost times must satisfy 0 < hover < end";
  }
  if (l.telemetry_silence_ns <= 0) return "telemetry silence timeout must be positive";
  if (!(l.control_period_s > 0)) return "control period must be positive";
  return nullptr;
}

const char* to_string(SafetyState s) {
  switch (s) {
    case SafetyState::kActive: return "active";
    case SafetyState::kHover: return "hover";
    case SafetyState::kSilent: return "silent";
    case SafetyState::kHold: return "hold";
    case SafetyState::kEnded: return "ended";
  }
  return "unknown";
}

const char* to_string(SafetyReason r) {
  switch (r) {
    case SafetyReason::kNone: return "none";
    case SafetyReason::kSubjectLost: return "subject lost";
    case SafetyReason::kSubjectLostTooLong: return "subject lost too long";
    case SafetyReason::kSubjectFound: return "subject found";
    case SafetyReason::kTelemetrySilent: return "telemetry silent";
    case SafetyReason::kTelemetryBack: return "telemetry back";
    case SafetyReason::kAuthorityLost: return "control authority lost";
    case SafetyReason::kRcNotInFMode: return "RC not in F mode";
    case SafetyReason::kBatteryLow: return "battery low";
    case SafetyReason::kVisionDeadlinesMissed: return "vision deadlines missed";
    case SafetyReason::kOperatorEnd: return "operator ended the shot";
    case SafetyReason::kOperatorResume: return "operator resumed";
  }
  return "unknown";
}

void SafetySupervisor::transition(SafetyState to, SafetyReason why, SafeCommand& out) {
  if (state_ == to) return;
  state_ = to;
  out.reason = why;
}

SafeCommand SafetySupervisor::step(const SafetyInputs& in, const Setpoint& wanted) {
  SafeCommand out;
  // 1. Mission state. Ending conditions first: they win over everything and are final.
  const bool telemetry_silent = in.now_ns - in.last_telemetry_ns > limits_.telemetry_silence_ns;
  const rt::TimeNs lost_for = in.subject_visible ? 0 : in.now_ns - in.subject_last_seen_ns;
  if (state_ != SafetyState::kEnded) {
    if (in.operator_end) {
      transition(SafetyState::kEnded, SafetyReason::kOperatorEnd, out);
    } else if (!in.have_authority) {
      transition(SafetyState::kEnded, SafetyReason::kAuthorityLost, out);
    } else if (!in.rc_in_f_mode) {
      transition(SafetyState::kEnded, SafetyReason::kRcNotInFMode, out);
    } else if (!(in.battery_percent >= limits_.min_battery_percent)) {
      transition(SafetyState::kEnded, SafetyReason::kBatteryLow, out);
    } else if (in.consecutive_vision_misses >= limits_.max_consecutive_vision_misses) {
      transition(SafetyState::kEnded, SafetyReason::kVisionDeadlinesMissed, out);
    } else if (lost_for >= limits_.subject_lost_end_ns) {
      transition(SafetyState::kEnded, SafetyReason::kSubjectLostTooLong, out);
    } else if (telemetry_silent) {
      transition(SafetyState::kSilent, SafetyReason::kTelemetrySilent, out);
    } else if (state_ == SafetyState::kSilent) {
      transition(SafetyState::kHold, SafetyReason::kTelemetryBack, out);
    } else if (state_ == SafetyState::kHold) {
      if (in.operator_resume) transition(SafetyState::kActive, SafetyReason::kOperatorResume, out);
    } else if (lost_for >= limits_.subject_lost_hover_ns) {
      transition(SafetyState::kHover, SafetyReason::kSubjectLost, out);
    } else if (state_ == SafetyState::kHover && in.subject_visible) {
      transition(SafetyState::kActive, SafetyReason::kSubjectFound, out);
    }
  } else if (telemetry_silent) {
    out.send = false;  // ended and silent: nothing to command either
  }
  out.state = state_;

  // 2. The setpoint: the wanted one only while filming; otherwise hover. Either way it goes through
  // the same limits, so a hover below the minimum altitude still climbs. A hover for a lost subject
  // keeps the wanted turn of the camera (DESIGN.md section 7 says "hover": the drone holds its
  // place; turning in place to look for the subject moves it nowhere).
  if (state_ == SafetyState::kSilent) {
    out.send = false;
    out.setpoint = Setpoint{};
    return out;
  }
  Setpoint base = state_ == SafetyState::kActive ? wanted : Setpoint{};
  if (state_ == SafetyState::kHover) {
    base.yaw_rate_rad_s = wanted.yaw_rate_rad_s;
    base.gimbal_pitch_rate_rad_s = wanted.gimbal_pitch_rate_rad_s;
  }
  out.setpoint = limit(in, base, out.limited);
  return out;
}

Setpoint SafetySupervisor::limit(const SafetyInputs& in, const Setpoint& wanted, std::uint32_t& limited) const {
  Setpoint s;
  s.vx_m_s = finite_or_zero(wanted.vx_m_s, limited);
  s.vy_m_s = finite_or_zero(wanted.vy_m_s, limited);
  s.vz_m_s = finite_or_zero(wanted.vz_m_s, limited);
  s.yaw_rate_rad_s = finite_or_zero(wanted.yaw_rate_rad_s, limited);
  s.gimbal_pitch_rate_rad_s = finite_or_zero(wanted.gimbal_pitch_rate_rad_s, limited);
  // Position-dependent limits need a trustworthy position; a non-finite one means hover in place.
  const bool position_ok = finite(in.position_m);
  const bool subject_ok = finite(in.subject_position_m) && finite(in.subject_height_m);
  const Vec3 p = position_ok ? in.position_m : Vec3{};
  const double look = kLookahead_s > limits_.control_period_s ? kLookahead_s : limits_.control_period_s;

  // Subject: keep at least min_subject_distance_m from the body (the vertical segment from feet to
  // head), and min_clearance_over_head_m above the head when horizontally closer than that.
  if (position_ok && subject_ok) {
    const Vec3 q = in.subject_position_m;
    const double head = q.z + in.subject_height_m;
    const double dx = p.x - q.x;
    const double dy = p.y - q.y;
    const double dh = std::sqrt(dx * dx + dy * dy);
    // The closest horizontal approach along the look-ahead path, not only at its end: a fast pass
    // has its end point beyond the subject, and checking that alone let fly-throughs cross the
    // keep-out cylinder up to 0.9 m below the clearance height (tests/imitation, IMT-015).
    const double vh2 = s.vx_m_s * s.vx_m_s + s.vy_m_s * s.vy_m_s;
    double tau = vh2 > 1e-12 ? -(dx * s.vx_m_s + dy * s.vy_m_s) / vh2 : 0.0;
    tau = tau < 0.0 ? 0.0 : (tau > look ? look : tau);
    const double fdx = dx + s.vx_m_s * tau;
    const double fdy = dy + s.vy_m_s * tau;
    const double fdh = std::sqrt(fdx * fdx + fdy * fdy);
    const bool above_head = p.z >= head + limits_.min_clearance_over_head_m;
    if (fdh < limits_.min_subject_distance_m && !above_head && dh > 1e-9) {
      // Remove the horizontal component towards the subject, allow at most closing to the limit.
      const double ux = dx / dh;
      const double uy = dy / dh;
      const double towards = -(s.vx_m_s * ux + s.vy_m_s * uy);
      const double allowed = (dh - limits_.min_subject_distance_m) / look;
      if (towards > allowed) {
        s.vx_m_s += (towards - allowed) * ux;
        s.vy_m_s += (towards - allowed) * uy;
        limited |= kLimitSubjectDistance;
      }
    }
    if (fdh < limits_.min_subject_distance_m && p.z < head + limits_.min_clearance_over_head_m) {
      // Inside the keep-out cylinder below the clearance height, or about to enter it: climb, never
      // descend (the approach is held at the cylinder above until the drone is over the clearance).
      const double climb = (head + limits_.min_clearance_over_head_m - p.z) / look;
      if (s.vz_m_s < climb) {
        s.vz_m_s = climb;
        limited |= kLimitOverhead;
      }
    }
  }

  // Geofence: no horizontal velocity component pointing out of the fence once the look-ahead point
  // is outside it; outside the fence, fly back in.
  if (position_ok) {
    const double r = horizontal_norm(p);
    const double fx = p.x + s.vx_m_s * look;
    const double fy = p.y + s.vy_m_s * look;
    if (r > 1e-9 && fx * fx + fy * fy > limits_.geofence_radius_m * limits_.geofence_radius_m) {
      const double ux = p.x / r;
      const double uy = p.y / r;
      const double outward = s.vx_m_s * ux + s.vy_m_s * uy;
      // Allowed outward speed shrinks to zero at the fence and is negative (inward) beyond it.
      const double allowed = (limits_.geofence_radius_m - r) / look;
      if (outward > allowed) {
        s.vx_m_s -= (outward - allowed) * ux;
        s.vy_m_s -= (outward - allowed) * uy;
        limited |= kLimitGeofence;
      }
    }
  }

  // Altitude band.
  if (position_ok) {
    const double fz = p.z + s.vz_m_s * look;
    if (fz < limits_.min_altitude_m) {
      const double v = (limits_.min_altitude_m - p.z) / look;
      if (s.vz_m_s < v) {
        s.vz_m_s = v;
        limited |= kLimitAltitude;
      }
    } else if (fz > limits_.max_altitude_m) {
      const double v = (limits_.max_altitude_m - p.z) / look;
      if (s.vz_m_s > v) {
        s.vz_m_s = v;
        limited |= kLimitAltitude;
      }
    }
  } else {
    s.vx_m_s = s.vy_m_s = s.vz_m_s = 0.0;  // no position: hover in place
    limited |= kLimitNonFinite;
  }

  // Rate limits last, so nothing above can push a value past them.
  const double h = std::sqrt(s.vx_m_s * s.vx_m_s + s.vy_m_s * s.vy_m_s);
  if (h > limits_.max_horizontal_speed_m_s) {
    const double k = limits_.max_horizontal_speed_m_s / h;
    s.vx_m_s *= k;
    s.vy_m_s *= k;
    limited |= kLimitSpeed;
  }
  const double vz = clamp(s.vz_m_s, -limits_.max_vertical_speed_m_s, limits_.max_vertical_speed_m_s);
  if (vz != s.vz_m_s) limited |= kLimitVertical;
  s.vz_m_s = vz;
  const double yr = clamp(s.yaw_rate_rad_s, -limits_.max_yaw_rate_rad_s, limits_.max_yaw_rate_rad_s);
  if (yr != s.yaw_rate_rad_s) limited |= kLimitYawRate;
  s.yaw_rate_rad_s = yr;
  double gp = clamp(s.gimbal_pitch_rate_rad_s, -limits_.max_gimbal_pitch_rate_rad_s, limits_.max_gimbal_pitch_rate_rad_s);
  if (finite(in.gimbal_pitch_rad)) {
    if (in.gimbal_pitch_rad <= limits_.min_gimbal_pitch_rad && gp < 0) gp = 0;
    if (in.gimbal_pitch_rad >= limits_.max_gimbal_pitch_rad && gp > 0) gp = 0;
  }
  if (gp != s.gimbal_pitch_rate_rad_s) limited |= kLimitGimbal;
  s.gimbal_pitch_rate_rad_s = gp;
  return s;
}

}  // namespace imitfilm::film
