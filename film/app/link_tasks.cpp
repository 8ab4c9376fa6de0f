// The link group (100 Hz): the DJI OSDK link and the DroneCAN peripherals.
#include <cstring>

#include "film/app/film_app.hpp"
#include "hal/can/dronecan/messages.hpp"
#include "hal/dji/wire.hpp"

namespace imitfilm::film::app {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;
// A retried bring-up request waits this long (the RC not in F mode, activation refused).
constexpr std::uint64_t kRetryUs = 1'000'000;
constexpr std::uint64_t kInProgressRetryUs = 200'000;
// After the supervisor ends the shot the aircraft hovers this long before authority is released.
constexpr rt::TimeNs kHoverBeforeReleaseNs = 2 * rt::kNsPerS;
// DJI developer app id sent at activation. The simulated flight controller accepts any; on the
// aircraft, set it to the id registered for this app (docs/board-setup.md).
constexpr std::uint32_t kAppId = 1;
constexpr rt::TimeNs kRangeStaleNs = rt::kNsPerS;

// NaN becomes 0 (no motion): converting a NaN to an integer is undefined behaviour.
float clamp_f(double v, double lo, double hi) {
  if (!(v == v)) return 0.0f;
  return static_cast<float>(v < lo ? lo : (v > hi ? hi : v));
}
std::int16_t ddeg(double rad_s) {
  const double d = rad_s == rad_s ? rad_s * kRadToDeg * 10.0 : 0.0;
  const double c = d < -32000.0 ? -32000.0 : (d > 32000.0 ? 32000.0 : d);
  return static_cast<std::int16_t>(c < 0 ? c - 0.5 : c + 0.5);
}
}  // namespace

double enu_yaw_from_dji_quaternion(float q0, float q1, float q2, float q3) {
  // The attitude quaternion rotates the NED ground frame into the body frame; its yaw is the
  // heading clockwise from North. ENU yaw is counter-clockwise from East: pi/2 - heading.
  const double w = q0, x = q1, y = q2, z = q3;
  const double heading = rt::det::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  return rt::det::wrap_pi(kPi / 2.0 - heading);
}

hal::dji::Setpoint to_dji_setpoint(const Setpoint& s) {
  hal::dji::Setpoint d;
  d.flag = hal::dji::setpoint_flag::kVelocityYawRate;
  d.x = static_cast<float>(s.vy_m_s);  // North
  d.y = static_cast<float>(s.vx_m_s);  // East
  d.z = static_cast<float>(s.vz_m_s);
  d.yaw = clamp_f(-s.yaw_rate_rad_s * kRadToDeg, -1000.0, 1000.0);  // clockwise degrees per second
  return d;
}

hal::dji::GimbalSpeed to_dji_gimbal_speed(double pitch_rate_rad_s) {
  hal::dji::GimbalSpeed g;
  g.pitch_ddeg_s = ddeg(pitch_rate_rad_s);
  g.yaw_ddeg_s = 0;
  g.roll_ddeg_s = 0;
  g.flag = hal::dji::GimbalSpeed::kTakeControl;
  return g;
}

void DjiLinkTask::latch(rt::TaskContext&) { app_->link_command_ = app_->control_slot_.published(); }

void DjiLinkTask::run(rt::TaskContext& ctx) {
  FilmApp& a = *app_;
  a.maybe_inject(ctx);
  a.dji_stream_.bind(&ctx);
  const std::uint64_t now_us = static_cast<std::uint64_t>(ctx.release_ns / rt::kNsPerUs);
  // The device supervisor reopens a vanished port; its effect reaches the link only through the
  // reads and writes, which are logged, so replay never calls it.
  if (!ctx.replaying() && a.devices_.dji_supervisor != nullptr) a.devices_.dji_supervisor->poll(now_us);
  const std::uint64_t in0 = a.dji_.stats().bytes_in, out0 = a.dji_.stats().bytes_out;
  const std::uint64_t telemetry_before = a.dji_.stats().telemetry_in;
  a.dji_.poll(now_us);
  LinkSnapshot& l = a.link_;

  hal::dji::LinkEvent ev;
  // Bounded: the event queue holds at most kEventQueueSize events.
  for (std::size_t i = 0; i < hal::dji::DjiLink::kEventQueueSize && a.dji_.next_event(ev); ++i) {
    switch (ev.kind) {
      case hal::dji::LinkEventKind::kAck: {
        a.request_pending_ = false;
        const std::uint16_t r = ev.ack_result();
        if (l.phase == LinkPhase::kActivating && ev.cmd_set == hal::dji::cmd::kSetActivation &&
            ev.cmd_id == hal::dji::cmd::kIdActivate) {
          if (r == static_cast<std::uint16_t>(hal::dji::ActivateResult::kSuccess)) {
            l.phase = LinkPhase::kSettingRates;
            a.next_request_us_ = now_us;
          } else {
            a.next_request_us_ = now_us + kRetryUs;
          }
        } else if (l.phase == LinkPhase::kSettingRates && ev.cmd_id == hal::dji::cmd::kIdBroadcastRates) {
          l.phase = LinkPhase::kObtainingAuthority;
          a.next_request_us_ = now_us;
        } else if (l.phase == LinkPhase::kObtainingAuthority && ev.cmd_set == hal::dji::cmd::kSetControl &&
                   ev.cmd_id == hal::dji::cmd::kIdAuthority) {
          if (r == static_cast<std::uint16_t>(hal::dji::AuthorityResult::kObtained)) {
            l.phase = LinkPhase::kFlying;
            l.authority = true;
          } else if (r == static_cast<std::uint16_t>(hal::dji::AuthorityResult::kInProgress)) {
            a.next_request_us_ = now_us + kInProgressRetryUs;
          } else {
            a.next_request_us_ = now_us + kRetryUs;  // RC not in F mode: ask again in a second
          }
        } else if (l.phase == LinkPhase::kReleasing && ev.cmd_set == hal::dji::cmd::kSetControl &&
                   ev.cmd_id == hal::dji::cmd::kIdAuthority) {
          l.phase = LinkPhase::kDone;
          l.authority = false;
        }
        break;
      }
      case hal::dji::LinkEventKind::kRequestTimeout:
        a.request_pending_ = false;
        a.next_request_us_ = now_us;
        ++l.request_timeouts;
        break;
      case hal::dji::LinkEventKind::kLinkUp: l.link_up = true; break;
      case hal::dji::LinkEventKind::kLinkLost: l.link_up = false; break;
      case hal::dji::LinkEventKind::kAuthorityLost:
        if (l.authority) l.authority_lost = true;
        l.authority = false;
        if (l.phase == LinkPhase::kFlying) l.phase = LinkPhase::kDone;
        break;
      case hal::dji::LinkEventKind::kStreamClosed: l.link_up = false; break;
      case hal::dji::LinkEventKind::kStreamOpened: break;
    }
  }
  if (a.dji_.stats().telemetry_in != telemetry_before) {
    l.telemetry = a.dji_.telemetry();
    l.seen_items = static_cast<std::uint16_t>(l.seen_items | l.telemetry.present);
    l.have_telemetry = true;
    l.last_telemetry_ns = ctx.release_ns;
    l.telemetry_pushes += static_cast<std::uint32_t>(a.dji_.stats().telemetry_in - telemetry_before);
  }

  // Bring-up: one acknowledged request at a time.
  if (!a.request_pending_ && now_us >= a.next_request_us_) {
    hal::dji::Status s = hal::dji::Status::kOk;
    bool sent = true;
    switch (l.phase) {
      case LinkPhase::kActivating: {
        hal::dji::ActivateRequest act;
        act.app_id = kAppId;
        s = a.dji_.request(act, now_us);
        break;
      }
      case LinkPhase::kSettingRates: {
        // Attitude, velocity, angular rate, position and gimbal at 100 Hz (the control loop's
        // inputs); RC, battery, flight status and control info at 10 Hz; the rest off.
        hal::dji::BroadcastRates rates;
        for (auto& r : rates.rate) r = hal::dji::RateCode::kOff;
        for (unsigned b : {0u, 1u, 3u, 4u, 5u, 8u}) rates.rate[b] = hal::dji::RateCode::k100Hz;
        for (unsigned b : {7u, 9u, 10u, 11u}) rates.rate[b] = hal::dji::RateCode::k10Hz;
        s = a.dji_.request(rates, now_us);
        break;
      }
      case LinkPhase::kObtainingAuthority: s = a.dji_.request(hal::dji::AuthorityRequest{}, now_us); break;
      case LinkPhase::kReleasing: {
        hal::dji::AuthorityRequest release;
        release.obtain = false;
        s = a.dji_.request(release, now_us);
        break;
      }
      case LinkPhase::kFlying:
      case LinkPhase::kDone: sent = false; break;
    }
    if (sent) {
      if (s == hal::dji::Status::kOk) {
        a.request_pending_ = true;
      } else {
        a.next_request_us_ = now_us + kRetryUs;
      }
    }
  }

  // Commands: one setpoint and one gimbal command per fresh control output, while flying.
  const ControlOutput& c = a.link_command_;
  if (l.phase == LinkPhase::kFlying && c.sequence != a.link_command_seen_) {
    a.link_command_seen_ = c.sequence;
    if (c.command.send) {
      const hal::dji::Setpoint sp = to_dji_setpoint(c.command.setpoint);
      const hal::dji::GimbalSpeed g = to_dji_gimbal_speed(c.gimbal_pitch_rate_rad_s);
      if (a.dji_.send(sp) == hal::dji::Status::kOk) {
        ++l.setpoints_sent;
        ++a.stats_.setpoints_sent;
      }
      if (a.dji_.send(g) == hal::dji::Status::kOk) ++a.stats_.gimbal_sent;
      std::uint8_t rec[17];
      rec[0] = sp.flag;
      hal::dji::wire::put_f32(rec + 1, sp.x);
      hal::dji::wire::put_f32(rec + 5, sp.y);
      hal::dji::wire::put_f32(rec + 9, sp.z);
      hal::dji::wire::put_f32(rec + 13, sp.yaw);
      ctx.emit(rt::RecordType::kSetpoint, channel::kSetpoint, rec, sizeof rec);
      std::uint8_t grec[8];
      hal::dji::wire::put_i16(grec, g.yaw_ddeg_s);
      hal::dji::wire::put_i16(grec + 2, g.roll_ddeg_s);
      hal::dji::wire::put_i16(grec + 4, g.pitch_ddeg_s);
      grec[6] = g.flag;
      grec[7] = 0;
      ctx.emit(rt::RecordType::kGimbalCommand, channel::kSetpoint, grec, sizeof grec);
    }
    // The shot is over: after a hover, hand the aircraft back.
    if (c.command.state == SafetyState::kEnded) {
      if (a.ended_since_ns_ < 0) a.ended_since_ns_ = ctx.release_ns;
      if (ctx.release_ns - a.ended_since_ns_ >= kHoverBeforeReleaseNs) {
        l.phase = LinkPhase::kReleasing;
        a.next_request_us_ = now_us;
      }
    }
  }
  a.dji_.poll(now_us);  // flush what was queued this tick
  const std::uint64_t bytes = (a.dji_.stats().bytes_in - in0) + (a.dji_.stats().bytes_out - out0);
  ctx.add_work(static_cast<std::uint32_t>(bytes > 0xFFFFFFFFu ? 0xFFFFFFFFu : bytes));
}

void DjiLinkTask::commit(rt::TaskContext&) {
  app_->link_slot_.pending() = app_->link_;
  app_->link_slot_.publish();
}

void CanLinkTask::run(rt::TaskContext& ctx) {
  FilmApp& a = *app_;
  a.maybe_inject(ctx);
  a.can_.bind(&ctx);
  RangeSnapshot& r = a.range_;
  // Bounded by what the bus can carry in one tick (boards: work::kCanLink = 133 frames).
  constexpr std::uint32_t kMaxFrames = 133;
  std::uint32_t n = 0;
  for (; n < kMaxFrames; ++n) {
    hal::can::CanFrame f;
    if (a.can_.receive(f) != hal::can::CanStatus::kOk) break;
    ++r.frames;
    hal::can::dronecan::Transfer t;
    if (a.reassembler_.accept(f, t) != hal::can::dronecan::TransferStatus::kComplete) continue;
    if (t.id.data_type_id != 1050) continue;  // uavcan.equipment.range_sensor.Measurement
    hal::can::dronecan::RangeMeasurement m;
    if (hal::can::dronecan::decode(t.payload, t.length, m) != hal::can::dronecan::MsgStatus::kOk) continue;
    ++r.measurements;
    if (m.reading_type == hal::can::dronecan::RangeMeasurement::kReadingValidRange && finite(m.range_m) &&
        m.range_m > 0.0f) {
      r.valid = true;
      r.range_m = m.range_m;
      r.at_ns = ctx.release_ns;
    }
  }
  // A reception attempt is the unit, including the one that found the queue empty.
  ctx.add_work(n + 1 > kMaxFrames ? kMaxFrames : n + 1);
  if (r.valid && ctx.release_ns - r.at_ns > kRangeStaleNs) r.valid = false;
}

void CanLinkTask::commit(rt::TaskContext&) {
  app_->range_slot_.pending() = app_->range_;
  app_->range_slot_.publish();
}

}  // namespace imitfilm::film::app
