#include "film/app/shot_planner.hpp"

#include <cmath>

namespace imitfilm::film::app {

namespace {
double clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }
double safe(double v) { return finite(v) ? v : 0.0; }
// A step shorter than this (a hovering start) says nothing about the line's direction.
constexpr double kMinLineStep_m = 0.05;
// The waypoint moved to `target`, or as far towards it as one step's speed limit allows (from where
// the camera is now). A target that is not finite (a subject estimate ~1e308 away) leaves the
// waypoint where it was.
void move_within_step(const PlannerConfig& planner, const CameraPose& pose, Vec3 target, Waypoint& wp) {
  const Vec3 step = target - pose.position_m;
  const double n = norm(step);
  if (!finite(target) || !finite(n)) return;
  const double limit = planner.max_speed_m_s * planner.step_s;
  if (n > limit && n > 0.0) target = pose.position_m + (limit / n) * step;
  wp.position_m = target;
  wp.moved = true;
}
// Distance keeping: the network's v says which way to move and its s how large the subject should
// be; when moving along v alone cannot reach that distance (an orbit's sideways v around a subject
// that walks away), the rest is closed horizontally towards or away from the subject, keeping the
// waypoint's height, within the step's speed limit.
void keep_distance(const PlannerConfig& planner, const CameraPose& pose, Vec3 q, Waypoint& wp) {
  const double dz = wp.position_m.z - q.z;
  const double d_star = wp.target_distance_m;
  if (!(d_star > 0.0) || !finite(d_star) || d_star * d_star <= dz * dz) return;
  const double h_star = std::sqrt(d_star * d_star - dz * dz);
  const Vec3 r{wp.position_m.x - q.x, wp.position_m.y - q.y, 0.0};
  const double h = horizontal_norm(r);
  if (!(h > 1e-3)) return;
  move_within_step(planner, pose, Vec3{q.x + r.x * (h_star / h), q.y + r.y * (h_star / h), wp.position_m.z}, wp);
}

// Viewpoint keeping (shot_planner.hpp): the waypoint turned about the subject towards the bearing
// subject heading - phi, keeping its horizontal distance and height.
void keep_viewpoint(const PlannerConfig& planner, const CameraPose& pose, Vec3 q, const Viewpoint& vp, double gain,
                    Waypoint& wp) {
  if (!finite(vp.subject_heading_rad) || !finite(vp.phi_rad)) return;
  if (!(gain > 0.0 && gain <= 1.0)) return;
  const Vec3 r{wp.position_m.x - q.x, wp.position_m.y - q.y, 0.0};
  const double h = horizontal_norm(r);
  if (!(h > 0.5) || !finite(h)) return;  // over the subject: no bearing to turn
  const double bearing = rt::det::atan2(r.y, r.x);
  const double error = rt::det::wrap_pi(vp.subject_heading_rad - vp.phi_rad - bearing);
  const double b = bearing + gain * error;
  move_within_step(planner, pose, Vec3{q.x + h * rt::det::cos(b), q.y + h * rt::det::sin(b), wp.position_m.z}, wp);
}

// The damped approach (shot_planner.hpp, approach_gain): the waypoint's horizontal distance from the
// subject's predicted centre q becomes the drone's distance from where the subject is now, plus
// `gain` of the way to the distance the waypoint has; its bearing from q and its height stay.
void approach_gently(const PlannerConfig& planner, const CameraPose& pose, Vec3 q, const Vec3* velocity, double gain,
                     Waypoint& wp) {
  if (!(gain > 0.0 && gain < 1.0)) return;
  Vec3 now = q;  // where the subject is now: q less the motion it is predicted to make in the step
  if (velocity != nullptr && finite(*velocity)) now = q - planner.step_s * *velocity;
  const Vec3 r{wp.position_m.x - q.x, wp.position_m.y - q.y, 0.0};
  const double h_wp = horizontal_norm(r);
  const double h_now = horizontal_norm(Vec3{pose.position_m.x - now.x, pose.position_m.y - now.y, 0.0});
  if (!(h_wp > 0.5) || !finite(h_wp) || !finite(h_now)) return;  // over the subject: no bearing to keep
  const double h = h_now + gain * (h_wp - h_now);
  move_within_step(planner, pose, Vec3{q.x + r.x * (h / h_wp), q.y + r.y * (h / h_wp), wp.position_m.z}, wp);
}

// The subject's horizontal offset from the line of the step (pose -> waypoint), while the drone moves
// and the subject is ahead on that line; false when not moving, passed, or no usable estimate.
bool offset_from_line_ahead(const CameraPose& pose, Vec3 q, const Waypoint& wp, Vec3& lateral) {
  const Vec3 step{wp.position_m.x - pose.position_m.x, wp.position_m.y - pose.position_m.y, 0.0};
  const double len = horizontal_norm(step);
  if (!(len > 1e-3) || !finite(len)) return false;
  const Vec3 u = (1.0 / len) * step;
  const Vec3 r{q.x - pose.position_m.x, q.y - pose.position_m.y, 0.0};
  const double along = dot(r, u);
  if (!(along > 0.0) || !finite(along)) return false;
  lateral = r - along * u;
  return true;
}

// Aiming (shot_planner.hpp): the step's horizontal direction of travel bent towards the subject
// while it is ahead.
void aim_at_subject(const PlannerConfig& planner, const CameraPose& pose, Vec3 q, Waypoint& wp) {
  Vec3 lateral{};
  if (!offset_from_line_ahead(pose, q, wp, lateral)) return;  // not moving, or passed: fly on
  move_within_step(planner, pose, wp.position_m + kAimGain * lateral, wp);
}

// Passing over (shot_planner.hpp, pass_over): a step whose line will pass within kPassOverRadius_m
// of the subject ahead climbs towards kPassOverClearance_m above its head (q is its centre).
void pass_over(const FilmConfig& config, const PlannerConfig& planner, const CameraPose& pose, Vec3 q, Waypoint& wp) {
  Vec3 lateral{};
  if (!offset_from_line_ahead(pose, q, wp, lateral)) return;
  const double over = q.z + 0.5 * config.subject_height_m + kPassOverClearance_m;
  if (!(horizontal_norm(lateral) < kPassOverRadius_m) || !(wp.position_m.z < over)) return;
  move_within_step(planner, pose, Vec3{wp.position_m.x, wp.position_m.y, over}, wp);
}

// Retreating (shot_planner.hpp, retreat_only): the step without its forward part along the
// camera's horizontal axis.
void retreat_only(const CameraPose& pose, Waypoint& wp) {
  const double fx = rt::det::cos(pose.yaw_rad), fy = rt::det::sin(pose.yaw_rad);
  const double forward = (wp.position_m.x - pose.position_m.x) * fx + (wp.position_m.y - pose.position_m.y) * fy;
  if (!(forward > 0.0) || !finite(forward)) return;
  wp.position_m.x -= forward * fx;
  wp.position_m.y -= forward * fy;
  wp.moved = !(wp.position_m.x == pose.position_m.x && wp.position_m.y == pose.position_m.y &&
               wp.position_m.z == pose.position_m.z);
}

// The subject's horizontal offset from the drone at the held line's planned pass (shot_planner.hpp,
// hold_line): where the subject filter's velocity takes it by then. Non-finite inputs count as 0,
// and a prediction that overflows falls back to the subject's position now.
Vec3 offset_at_pass(const CameraPose& pose, Vec3 q, const HeldLine& line) {
  const double t = finite(line.pass_in_s) && line.pass_in_s > 0.0 ? line.pass_in_s : 0.0;
  const Vec3 v = finite(line.subject_velocity_m_s) ? line.subject_velocity_m_s : Vec3{};
  const Vec3 now{q.x - pose.position_m.x, q.y - pose.position_m.y, 0.0};
  const Vec3 then{now.x + t * v.x, now.y + t * v.y, 0.0};
  return finite(then) ? then : now;
}

Vec3 left_of(Vec3 u) { return Vec3{-u.y, u.x, 0.0}; }

// The held line's first direction (hold_line): the network's step, turned towards the pass point
// where it would miss the subject by more than kFlyByMaxMissRatio of the distance (or leave it
// behind), keeping the side; the miss is then at least kFlyByMinMiss_m, kept for re-aiming.
void fix_line(const CameraPose& pose, Vec3 q, Vec3 step_direction, HeldLine& line) {
  line.direction = step_direction;
  line.set = true;
  const Vec3 r = offset_at_pass(pose, q, line);
  const double d = horizontal_norm(r);
  if (finite(d) && d > 1.0) {
    const double along = dot(r, line.direction);
    const Vec3 lateral = r - along * line.direction;
    const double l = horizontal_norm(lateral);
    if (!(along > 0.0) || l > kFlyByMaxMissRatio * d) {
      // The direction to the pass point turned by asin(kFlyByMaxMissRatio) away from the subject's
      // side (the subject on the left: turned clockwise), so that the subject stays on that side.
      const Vec3 towards = (1.0 / d) * r;
      const double side = dot(r, left_of(line.direction)) < 0.0 ? -1.0 : 1.0;
      const double sn = kFlyByMaxMissRatio, cs = std::sqrt(1.0 - sn * sn);
      line.direction = cs * towards - (side * sn) * left_of(towards);
    }
    const double miss = dot(r, left_of(line.direction));
    line.miss_m = miss < 0.0 ? -std::fmax(-miss, kFlyByMinMiss_m) : std::fmax(miss, kFlyByMinMiss_m);
  }
  line.first_direction = line.direction;
}

// Re-aiming (hold_line): the direction that passes the predicted subject at the kept miss (two fixed
// iterations, the miss is measured across the line), within kFlyByMaxReaimRad of the first one.
void reaim_line(const CameraPose& pose, Vec3 q, HeldLine& line) {
  const Vec3 r = offset_at_pass(pose, q, line);
  if (!finite(line.miss_m)) return;
  for (int i = 0; i < 2; ++i) {
    const Vec3 aim = r - line.miss_m * left_of(line.direction);
    const double n = horizontal_norm(aim);
    if (!(n > 1.0) || !finite(n)) return;  // at the pass point: keep the line
    line.direction = (1.0 / n) * aim;
  }
  const double first = rt::det::atan2(line.first_direction.y, line.first_direction.x);
  const double turned = rt::det::wrap_pi(rt::det::atan2(line.direction.y, line.direction.x) - first);
  const double b = first + clamp(turned, -kFlyByMaxReaimRad, kFlyByMaxReaimRad);
  line.direction = Vec3{rt::det::cos(b), rt::det::sin(b), 0.0};
}

// The held line (shot_planner.hpp, hold_line): fixed at the first step that moves horizontally and
// re-aimed until kFlyByReaimUntilS before the pass; every later step goes along it, at the waypoint's
// height, as far as `step_m` allows.
void hold_line(const CameraPose& pose, Vec3 q, double step_m, HeldLine& line, Waypoint& wp) {
  const Vec3 step{wp.position_m.x - pose.position_m.x, wp.position_m.y - pose.position_m.y, 0.0};
  const double len = horizontal_norm(step);
  if (!finite(len)) return;
  if (!line.set) {
    if (len > kMinLineStep_m) fix_line(pose, q, (1.0 / len) * step, line);
    return;
  }
  if (finite(line.pass_in_s) && line.pass_in_s > kFlyByReaimUntilS) reaim_line(pose, q, line);
  // The full step, less what the waypoint climbs or sinks (the ray search's height), within step_m.
  const double dz = wp.position_m.z - pose.position_m.z;
  const double room = finite(step_m) && step_m > 0.0 ? step_m * step_m - dz * dz : 0.0;
  const double forward = finite(room) && room > 0.0 ? std::sqrt(room) : 0.0;
  wp.position_m.x = pose.position_m.x + forward * line.direction.x;
  wp.position_m.y = pose.position_m.y + forward * line.direction.y;
  wp.moved = forward > 0.0 || wp.position_m.z != pose.position_m.z;
}

// The pace before a held line's pass (shot_planner.hpp, pace_m_s): the speed that reaches the pass
// point at the pass time, within [kFlyByMinPace, pace]; the pace itself once the pass is due or the
// pass point is behind.
double pace_to_pass(const CameraPose& pose, Vec3 q, const HeldLine& line, double pace) {
  if (!line.set || !(finite(line.pass_in_s) && line.pass_in_s > 0.0)) return pace;
  const double along = dot(offset_at_pass(pose, q, line), line.direction);
  if (!(along > 0.0) || !finite(along)) return pace;
  return std::fmin(std::fmax(along / line.pass_in_s, kFlyByMinPace), pace);
}

// The held orbit (shot_planner.hpp, hold_orbit): fixed at the first step that moves horizontally,
// with the radius the network's s asks for (the ray search's distance at the waypoint's height; the
// drone's own distance where that distance is below the waypoint's height over the subject), the
// sense of the network's step round the subject, and the rate; every later step goes round the
// subject's predicted centre by rate * step_s from the drone's bearing, at the held radius and height.
void hold_orbit(const PlannerConfig& planner, const CameraPose& pose, Vec3 q, HeldOrbit& orbit, Waypoint& wp) {
  const Vec3 r{pose.position_m.x - q.x, pose.position_m.y - q.y, 0.0};
  const double h = horizontal_norm(r);
  if (!(h > 0.5) || !finite(h)) return;  // over the subject: no bearing to go round
  if (!orbit.set) {
    const Vec3 step{wp.position_m.x - pose.position_m.x, wp.position_m.y - pose.position_m.y, 0.0};
    if (!(horizontal_norm(step) > kMinLineStep_m) || !finite(wp.position_m.z)) return;
    const double dz = wp.position_m.z - q.z;
    const double d = wp.target_distance_m;
    const double radius = finite(d) && finite(dz) && d * d > dz * dz ? std::sqrt(d * d - dz * dz) : h;
    orbit.radius_m = clamp(radius, kOrbitMinRadius_m, kOrbitMaxRadius_m);
    orbit.height_m = wp.position_m.z;
    orbit.sense = r.x * step.y - r.y * step.x < 0.0 ? -1.0 : 1.0;
    const double sweep = finite(orbit.segment_s) && orbit.segment_s > 0.0 ? kOrbitMinSweepRad / orbit.segment_s : 0.0;
    orbit.rate_rad_s = std::fmin(std::fmax(kOrbitRate, sweep), kOrbitMaxSpeed / orbit.radius_m);
    orbit.set = true;
  }
  const double b = rt::det::atan2(r.y, r.x) + orbit.sense * orbit.rate_rad_s * planner.step_s;
  const Vec3 on_circle{q.x + orbit.radius_m * rt::det::cos(b), q.y + orbit.radius_m * rt::det::sin(b), orbit.height_m};
  move_within_step(planner, pose, on_circle, wp);
}

}  // namespace

Action sanitize_action(const float next[7]) {
  Action act;
  for (int i = 0; i < 3; ++i) act.w[i] = clamp(safe(next[i]), -3.0, 3.0);
  double vn = 0.0;
  for (int i = 0; i < 3; ++i) vn += safe(next[3 + i]) * safe(next[3 + i]);
  vn = finite(vn) && vn > 0.0 ? std::sqrt(vn) : 0.0;
  for (int i = 0; i < 3; ++i) {
    // A float squared fits in a double, so vn is finite and c / vn lies in [-1, 1].
    const double c = safe(next[3 + i]);
    act.v[i] = vn > 1.0 ? c / vn : c;
  }
  act.s = clamp(safe(next[6]), 0.0, 1.0);
  return act;
}

Waypoint plan_next_waypoint(const FilmConfig& config, const PlannerConfig& planner, const CameraPose& pose, Vec3 q,
                            const Action* action, PlanRules rules, const Viewpoint* viewpoint, HeldLine* line,
                            bool subject_seen, HeldOrbit* orbit, const Vec3* subject_velocity_m_s) {
  // Not seen: hold and look where the subject should be (rules.reacquire), as before the first action.
  if (!subject_seen && rules.reacquire) action = nullptr;
  PlannerConfig paced = planner;
  if (rules.pace_m_s > 0.0 && rules.pace_m_s < paced.max_speed_m_s) paced.max_speed_m_s = rules.pace_m_s;
  if (action != nullptr && rules.hold_line && line != nullptr && finite(q))
    paced.max_speed_m_s = pace_to_pass(pose, q, *line, paced.max_speed_m_s);
  Action act = action != nullptr ? *action : Action{};
  Waypoint wp = plan_waypoint(paced, config.intrinsics, pose, q, act);
  if (action == nullptr) {
    wp.position_m = pose.position_m;  // no target distance yet: stay where the operator put us
    wp.moved = false;
  }
  if (!finite(q)) return wp;
  if (action != nullptr && rules.hold_line && line != nullptr)
    hold_line(pose, q, paced.max_speed_m_s * paced.step_s, *line, wp);
  if (action != nullptr && rules.hold_orbit && orbit != nullptr) hold_orbit(planner, pose, q, *orbit, wp);
  if (action != nullptr && rules.keep_distance) keep_distance(planner, pose, q, wp);
  if (action != nullptr) approach_gently(planner, pose, q, subject_velocity_m_s, rules.approach_gain, wp);
  if (action != nullptr && rules.keep_viewpoint && viewpoint != nullptr)
    keep_viewpoint(planner, pose, q, *viewpoint, rules.viewpoint_gain, wp);
  if (action != nullptr && rules.aim_at_subject) aim_at_subject(planner, pose, q, wp);
  if (action != nullptr && rules.pass_over) pass_over(config, planner, pose, q, wp);
  if (action != nullptr && rules.retreat_only) retreat_only(pose, wp);
  // Framing assist: the network's w turns the camera as the demo's camera turned; this keeps the
  // subject in the picture against the drift that an open-loop w accumulates.
  if (action != nullptr && !rules.framing_assist) return wp;
  const double gain = action == nullptr ? 1.0 : (rules.tight_framing ? kTightFramingGain : config.framing_gain);
  const double db = rules.tight_framing ? kTightFramingDeadBandRad : config.framing_dead_band_rad;
  const Vec3 d = q - wp.position_m;
  if (!(horizontal_norm(d) > 0.5)) return wp;  // overhead: the bearing is meaningless
  const double bearing = rt::det::atan2(d.y, d.x);
  const double ey = rt::det::wrap_pi(bearing - wp.yaw_rad);
  if (ey > db) wp.yaw_rad = rt::det::wrap_pi(wp.yaw_rad + gain * (ey - db));
  if (ey < -db) wp.yaw_rad = rt::det::wrap_pi(wp.yaw_rad + gain * (ey + db));
  const double elevation = rt::det::atan2(d.z, horizontal_norm(d));
  const double ep = elevation - wp.gimbal_pitch_rad;
  if (ep > db) wp.gimbal_pitch_rad += gain * (ep - db);
  if (ep < -db) wp.gimbal_pitch_rad += gain * (ep + db);
  wp.gimbal_pitch_rad = clamp(wp.gimbal_pitch_rad, planner.min_gimbal_pitch_rad, planner.max_gimbal_pitch_rad);
  return wp;
}

double within_demo_framing(const StyleSegment& seg, PlanRules rules, double s) {
  const double median = seg.framing_s;
  if (rules.steady_distance && median > 0.0) return clamp(s, kSteadyFraming * median, median / kSteadyFraming);
  if (seg.framing_range[1] > 0.0f) return clamp(s, 0.85 * seg.framing_range[0], seg.framing_range[1] / 0.85);
  if (median > 0.0) return clamp(s, 0.85 * median, median / 0.85);
  return s;
}

PlanRules plan_rules_for(Style style) {
  PlanRules r;
  if (style == Style::kFlyThrough) {
    r.framing_assist = false;
    r.keep_distance = false;
    r.aim_at_subject = true;
    r.pass_over = true;
    r.reacquire = false;
  }
  if (style == Style::kFlyBy) {
    r.keep_distance = false;
    r.hold_line = true;
    r.pass_over = true;
    r.pace_m_s = kFlyByPace;
  }
  if (style == Style::kFollow || style == Style::kSuperDolly) r.keep_viewpoint = true;
  if (style == Style::kFollow) {
    r.approach_gain = kFollowApproachGain;
    r.tight_framing = true;
  }
  if (style == Style::kSuperDolly) {
    r.retreat_only = true;
    r.viewpoint_gain = kSuperDollyViewpointGain;
  }
  if (style == Style::kOrbiting) {
    r.steady_distance = true;
    r.hold_orbit = true;
    r.keep_distance = false;
  }
  return r;
}

PlanRules look_back_if_more_to_fly(PlanRules rules, bool segments_after, double subject_lost_s) {
  if (segments_after && subject_lost_s >= kLookBackAfterS) rules.reacquire = true;
  return rules;
}

}  // namespace imitfilm::film::app
