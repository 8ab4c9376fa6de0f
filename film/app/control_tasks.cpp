// The control group (50 Hz): state estimate, tracking control, the safety supervisor.
#include "film/app/film_app.hpp"
#include "hal/dji/wire.hpp"

namespace imitfilm::film::app {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kEarthRadiusM = 6378137.0;  // WGS-84 equatorial radius (local tangent plane)
constexpr rt::TimeNs kVisionPeriodNs = 250 * rt::kNsPerMs;
constexpr rt::TimeNs kControlPeriodNs = 20 * rt::kNsPerMs;
// The RC's mode channel reads +8000 in F mode; anything above half of it counts (DESIGN.md s.8).
constexpr std::int16_t kFModeThreshold = 4000;
// Ops of one estimate step counted as multiply-adds: two lat/lon conversions, the quaternion yaw,
// the velocity rotation (the unit of work::kStateEstimate).
constexpr std::uint32_t kEstimateMacs = 64;

double quiet_nan() { return __builtin_nan(""); }
}  // namespace

void StateEstimateTask::latch(rt::TaskContext& ctx) {
  FilmApp& a = *app_;
  a.control_link_ = a.link_slot_.published();
  a.control_range_ = a.range_slot_.published();
  const std::uint64_t v = a.vision_slot_.version();
  a.control_vision_ = a.vision_slot_.published();
  if (v != a.control_vision_version_) {
    a.control_vision_version_ = v;
    a.last_vision_commit_ns_ = ctx.release_ns;
    // A vision job is committed at the first 250 ms boundary after it finished: one committed
    // later than its own deadline (release + period; seen here within one control period) missed it.
    const bool late = ctx.release_ns - a.control_vision_.frame_ns > kVisionPeriodNs + kControlPeriodNs;
    a.vision_late_streak_ = late ? a.vision_late_streak_ + 1 : 0;
  }
}

void update_estimate(const LinkSnapshot& l, const RangeSnapshot& r, EstimateHome& home, DroneEstimate& e) {
  const hal::dji::Telemetry& t = l.telemetry;
  // Items come at different rates (battery and RC at 10 Hz): a field holds the latest value of
  // its item once any push has carried it.
  const std::uint16_t seen = l.seen_items;
  if (l.have_telemetry && (seen & hal::dji::telemetry_bit::kPosition) != 0 && finite(t.latitude_rad) &&
      finite(t.longitude_rad) && t.latitude_rad > -1.6 && t.latitude_rad < 1.6) {
    if (!home.set) {
      home.set = true;
      home.lat_rad = t.latitude_rad;
      home.lon_rad = t.longitude_rad;
    }
    const double north = (t.latitude_rad - home.lat_rad) * kEarthRadiusM;
    const double east = (t.longitude_rad - home.lon_rad) * kEarthRadiusM * rt::det::cos(home.lat_rad);
    e.position_m = Vec3{east, north, static_cast<double>(t.height_m)};
    e.valid = finite(e.position_m);
  }
  if ((seen & hal::dji::telemetry_bit::kVelocity) != 0) {
    e.velocity_m_s = Vec3{t.velocity_m_s.y, t.velocity_m_s.x, t.velocity_m_s.z};
  }
  if ((seen & hal::dji::telemetry_bit::kQuaternion) != 0) {
    e.yaw_rad = enu_yaw_from_dji_quaternion(t.q0, t.q1, t.q2, t.q3);
  }
  // Body rates are FRD: a positive z rate turns clockwise seen from above; ENU yaw turns the other way.
  if ((seen & hal::dji::telemetry_bit::kAngularRate) != 0) e.yaw_rate_rad_s = -t.angular_rate_rad_s.z;
  if ((seen & hal::dji::telemetry_bit::kGimbal) != 0) e.gimbal_pitch_rad = t.gimbal_pitch_deg * kDegToRad;
  if ((seen & hal::dji::telemetry_bit::kBattery) != 0) e.battery_percent = t.battery_percent;
  if ((seen & hal::dji::telemetry_bit::kRc) != 0) e.rc_in_f_mode = t.rc_mode > kFModeThreshold;
  e.authority_lost = l.authority_lost;
  e.flying = l.phase == LinkPhase::kFlying;
  e.last_telemetry_ns = l.last_telemetry_ns;
  e.range_valid = r.valid;
  e.range_m = r.range_m;
}

void StateEstimateTask::run(rt::TaskContext& ctx) {
  FilmApp& a = *app_;
  a.maybe_inject(ctx);
  const LinkSnapshot& l = a.control_link_;
  if (a.last_vision_commit_ns_ < 0) a.last_vision_commit_ns_ = ctx.release_ns;  // the flight's first job
  update_estimate(l, a.control_range_, a.home_, a.estimate_);
  ctx.add_work(kEstimateMacs);
  // Vision deadlines: a vision job that finished in time is committed at every 250 ms boundary, so
  // the time since the last commit says how many vision deadlines in a row have passed without one.
  // Two ways to miss vision deadlines in a row: jobs that keep finishing late (each committed a
  // period late), and a job that does not finish at all (no commit for whole periods).
  const rt::TimeNs since = ctx.release_ns - a.last_vision_commit_ns_;
  const std::uint32_t waiting = since > 0 ? static_cast<std::uint32_t>(since / kVisionPeriodNs) : 0;
  a.consecutive_vision_misses_ = waiting > a.vision_late_streak_ ? waiting : a.vision_late_streak_;
  if (a.consecutive_vision_misses_ > a.stats_.vision_misses_max) a.stats_.vision_misses_max = a.consecutive_vision_misses_;
}

void StateEstimateTask::commit(rt::TaskContext&) {
  app_->estimate_slot_.pending() = app_->estimate_;
  app_->estimate_slot_.publish();
}

void TrackingControlTask::latch(rt::TaskContext&) {}

void TrackingControlTask::run(rt::TaskContext& ctx) {
  FilmApp& a = *app_;
  a.maybe_inject(ctx);
  const DroneEstimate& e = a.estimate_;  // this job's estimate (same group, earlier task)
  const VisionOutput& v = a.control_vision_;
  Setpoint s{};
  if (v.have_waypoint && e.valid) {
    const double since_plan_s = static_cast<double>(ctx.release_ns - v.frame_ns) * 1e-9;
    s = track_waypoint(a.tracking_, v.waypoint, since_plan_s, e.position_m, e.yaw_rad, e.gimbal_pitch_rad);
  }
  a.wanted_ = s;
  ctx.add_work(2);  // one velocity/yaw-rate setpoint and one gimbal rate
}

void SafetySupervisorTask::run(rt::TaskContext& ctx) {
  FilmApp& a = *app_;
  a.maybe_inject(ctx);
  const DroneEstimate& e = a.estimate_;
  const VisionOutput& v = a.control_vision_;
  // The operator's buttons, logged so replay presses them at the same tick.
  std::uint8_t buttons[2] = {0, 0};
  const rt::LoggedInput op{rt::RecordType::kInputBytes, channel::kOperator};
  const long n = op.read(ctx, buttons, sizeof buttons, [&](std::uint8_t* b, std::size_t) -> std::size_t {
    bool end = false, resume = false;
    if (a.devices_.operator_port != nullptr) a.devices_.operator_port->read(end, resume);
    b[0] = end ? 1 : 0;
    b[1] = resume ? 1 : 0;
    return 2;
  });
  const bool operator_end = n == 2 && buttons[0] == 1;
  const bool operator_resume = n == 2 && buttons[1] == 1;

  ControlOutput& out = a.control_;
  // The supervisor takes over once the aircraft is ours (authority obtained, telemetry flowing):
  // before that nothing is commanded, and the silence and lost-subject clocks have not started.
  if (!a.supervising_ && e.flying && e.last_telemetry_ns > 0) {
    a.supervising_ = true;
    a.supervising_since_ns_ = ctx.release_ns;
  }
  if (!a.supervising_) {
    out.command = SafeCommand{};
    out.command.send = false;
  } else {
    SafetyInputs in;
    in.now_ns = ctx.release_ns;
    in.last_telemetry_ns = e.last_telemetry_ns;
    in.position_m = e.valid ? e.position_m : Vec3{quiet_nan(), quiet_nan(), quiet_nan()};
    in.velocity_m_s = e.velocity_m_s;
    in.yaw_rad = e.yaw_rad;
    in.gimbal_pitch_rad = e.gimbal_pitch_rad;
    in.subject_visible = v.subject_visible;
    in.subject_last_seen_ns =
        v.subject_last_seen_ns > a.supervising_since_ns_ ? v.subject_last_seen_ns : a.supervising_since_ns_;
    in.subject_position_m = v.have_subject ? v.subject_feet_m : Vec3{quiet_nan(), quiet_nan(), quiet_nan()};
    in.subject_height_m = a.config_.subject_height_m;
    in.have_authority = !e.authority_lost;
    in.rc_in_f_mode = e.rc_in_f_mode;
    in.battery_percent = e.battery_percent;
    in.consecutive_vision_misses = a.consecutive_vision_misses_;
    in.operator_end = operator_end || v.mission_done;
    in.operator_resume = operator_resume;
    out.command = a.safety_.step(in, a.wanted_);
    if (out.command.reason != SafetyReason::kNone) a.last_reason_ = out.command.reason;
  }
  out.gimbal_pitch_rate_rad_s = out.command.setpoint.gimbal_pitch_rate_rad_s;
  out.vision_misses_max = a.stats_.vision_misses_max;
  ++out.sequence;
  ctx.add_work(16);  // every limit and rule of DESIGN.md s.7 is checked once (work::kSafetyChecks)

  // The supervisor's decision, compared in replay.
  std::uint8_t rec[28];
  rec[0] = static_cast<std::uint8_t>(out.command.state);
  rec[1] = static_cast<std::uint8_t>(out.command.reason);
  rec[2] = out.command.send ? 1 : 0;
  rec[3] = 0;
  hal::dji::wire::put_u32(rec + 4, out.command.limited);
  hal::dji::wire::put_f32(rec + 8, static_cast<float>(out.command.setpoint.vx_m_s));
  hal::dji::wire::put_f32(rec + 12, static_cast<float>(out.command.setpoint.vy_m_s));
  hal::dji::wire::put_f32(rec + 16, static_cast<float>(out.command.setpoint.vz_m_s));
  hal::dji::wire::put_f32(rec + 20, static_cast<float>(out.command.setpoint.yaw_rate_rad_s));
  hal::dji::wire::put_f32(rec + 24, static_cast<float>(out.command.setpoint.gimbal_pitch_rate_rad_s));
  ctx.emit(rt::RecordType::kState, channel::kStateSafety, rec, sizeof rec);
}

void SafetySupervisorTask::commit(rt::TaskContext&) {
  app_->control_slot_.pending() = app_->control_;
  app_->control_slot_.publish();
}

}  // namespace imitfilm::film::app
