#pragma once
// From the action network's output to the next waypoint, as pure functions (film/app/README.md,
// FAPP-020..FAPP-022): the vision task calls them, and the property test feeds them random, NaN and
// infinite network outputs to show that whatever comes out, the setpoint that leaves the runtime is
// finite and inside the limits.

#include "film/app/film_config.hpp"
#include "film/motion/camera_model.hpp"
#include "film/motion/waypoint_planner.hpp"
#include "film/style/segmenter.hpp"

namespace imitfilm::film::app {

// The network's raw output (w 3, v 3, s 1) as an Action: non-finite values become 0, w is clamped
// to +-3 rad/s, a v longer than 1 is normalised (a shorter one keeps its length: the training
// labels are zero for a hovering camera), s is clamped to [0, 1].
Action sanitize_action(const float next[7]);

// What the planner adds to the ray search of DESIGN.md section 7 in one segment, chosen by the
// segment's style (plan_rules_for; the table and the measurements are in film/app/README.md,
// "Per-style rules"). All of them are ours, not the paper's, and each is a bounded correction of
// the waypoint, never more than one step's speed limit:
//  - framing_assist: keeps the subject in the picture against the drift of an open-loop w. Off
//    for a fly-through, whose camera passes the subject without rotating.
//  - keep_distance: closes a distance that moving along v cannot reach (an orbit round a subject
//    that walks away). Off for a fly-through (it pulled the drone back to the near side) and a
//    fly-by (it bent the straight line into an arc round the subject).
//  - keep_viewpoint (follow, super-dolly): these styles are defined by where the camera is
//    relative to the subject's heading (behind it, ahead of it), and the demo says which side
//    (style file start_orient). When the subject turns, the network's v (heading frame, pointing at
//    the subject) follows it round a pursuit curve and ends up beside it; this turns the waypoint
//    about the subject towards the demo's viewpoint, viewpoint_gain of the angle per waypoint, at
//    the waypoint's horizontal distance and height. A super-dolly turns faster
//    (kSuperDollyViewpointGain): ahead of a subject that turns, at kViewpointGain it lagged so far
//    that the subject faced the camera in only 74 % of the frames of two flights (the style wants
//    80 %); a follow at 0.4-0.6 moved one flight of 20 either way.
//  - approach_gain (follow, kFollowApproachGain): the ray search puts the waypoint at the network's
//    distance in one step, and with the drone's velocity loop lagging (the M100's time constant is
//    about 0.5 s) that loop rang: follows surged and stopped every 2.5-3 s (0.2 to 4.3 m/s behind a
//    subject walking at 1.0-1.6 m/s) and the distance swung by more than the quarter of its median
//    the style allows in 17 of 80 flights. The waypoint's horizontal distance from the subject is
//    set to the drone's distance from where the subject is now (its predicted centre less its
//    velocity times the step; the velocity is the subject filter's, so a drone at the distance
//    keeps pace) plus this share of the way to the distance the ray search chose. 0 (or anything
//    outside (0, 1)) leaves the ray search's distance.
//  - tight_framing (follow): a follow's camera looks where the subject walks, which from behind is
//    at the subject; the framing assist's default (FilmConfig framing_gain 0.5 beyond a 0.1 rad
//    dead band) left the camera 10-30 degrees behind the subject's bearing in turns, and the
//    judge's 45-degree heading limit failed. This corrects kTightFramingGain of the error beyond
//    kTightFramingDeadBandRad instead (once there is an action; before it the gain is 1 as always).
//  - aim_at_subject (fly-through): the camera does not turn, and the network's v in that fixed
//    frame hardly steers towards where a walking subject will be (flights passed it 3-8 m to the
//    side). While the subject is ahead, the waypoint moves sideways by kAimGain of the subject's
//    horizontal offset from the line of travel; yaw and pitch are untouched.
//  - pass_over (fly-through, fly-by): a line that will pass within kPassOverRadius_m of the subject
//    ahead climbs to kPassOverClearance_m above its head before the pass. The safety supervisor
//    (3 m from the body unless 2 m above the head) otherwise held the drone off at 3 m while it
//    climbed: fly-throughs passed 3-5 m beside the subject and fly-by lines bent round it.
//  - steady_distance (orbiting): an orbit keeps one distance, but the network's s wandered over
//    the demo's whole framing range and the drone followed it in and out by more than a quarter
//    of the distance; within_demo_framing() then holds s within kSteadyFraming of the median.
//  - hold_orbit (orbiting, instead of keep_distance): an orbit is a circle round the subject at one
//    radius, but the ray search along the network's v, with distance keeping, swung the drone in
//    and out (one flight from 9 to 14.4 to 5.9 m in 6 s, at up to 7.3 m/s) and, where the subject
//    turned with the drone, hardly swept round it (read as super-dolly, follow or fly-through). The
//    circle (HeldOrbit) is fixed at the segment's first moving waypoint: the radius for the
//    network's s there (after steady_distance), within [kOrbitMinRadius_m, kOrbitMaxRadius_m], the
//    waypoint's height, and the sense (clockwise or not) of the network's step round the subject;
//    every later waypoint goes round the subject's predicted centre at kOrbitRate (the demos' 0.1-
//    0.35 rad/s), at least kOrbitMinSweepRad in the segment, at most kOrbitMaxSpeed round the circle.
//  - hold_line (fly-by): a fly-by is a straight line, but the network's v is in the heading frame,
//    and the heading turns with the camera that follows the subject, so the path bent into a
//    pursuit curve round it. The line's horizontal direction is fixed at the segment's first
//    moving waypoint (HeldLine), and the drone flies on along it at every later step, whatever
//    the network's v says along it (a fly-by never stops: flights whose v turned back along the
//    line hovered and were read as orbits). The line is aimed where the pass will happen:
//     - where the subject will be at the segment's pass (kFlyByPassAt of the segment, the middle
//       of the demos' 0.3-0.7), from the subject filter's velocity; the subjects walked 20-26 m
//       in the 18 s that the closed loop's fly-bys were judged on, and lines aimed at where the
//       subject was missed it by most of that;
//     - missing it by at most kFlyByMaxMissRatio of the distance to that point, and by at least
//       kFlyByMinMiss_m, on the side the network chose. Lines that missed by a third or more of
//       the distance were read as orbits: from 11-25 m away (the demos started 12-79 m away) the
//       pass was a slow arc;
//     - re-aimed each step until kFlyByReaimUntilS before the pass, as the velocity estimate
//       settles, but never more than kFlyByMaxReaimRad off the first direction (the simulator's
//       judge wants a straight line: a bend of 23 degrees would reach its 10 % limit).
//  - pace_m_s (fly-by, kFlyByPace): on a line that passes the subject the ray search never meets
//    the wanted distance, so it went to the ray's closest approach at the speed limit (7.2-7.6 m/s
//    flown, demos 1.7-5.7 m/s) and passed so fast and close that the camera lost the subject. The
//    step is limited to this speed; 0 leaves the planner's limit. With a held line, before the pass
//    the step is slower still: the speed that reaches the pass point at the pass time, at least
//    kFlyByMinPace. At 4 m/s from 11-25 m away, the flights passed at 0.07-0.36 of the segment and
//    filmed mostly the drone flying away from its subject, which read as orbit, follow or
//    super-dolly.
//  - retreat_only (super-dolly): a super-dolly moves backwards before a subject that walks at it,
//    but distance and viewpoint keeping stepped towards the subject in 21-30 % of the moving frames
//    of the failing flights (the style allows 20 %); the step's forward part along the camera's
//    horizontal axis is removed.
//  - reacquire (every style but fly-through): while the subject is not seen, the waypoint holds
//    the position and turns the camera to the predicted subject, as before the first action; the
//    safety supervisor's hover lets that turn through (film/safety). Without it, a camera that lost
//    a subject at a fast pass hovered looking away until the shot ended. A fly-through's camera
//    does not turn, and its subject is behind it after the pass by design.
inline constexpr double kViewpointGain = 0.25;
inline constexpr double kSuperDollyViewpointGain = 0.6;
struct PlanRules {
  bool framing_assist = true;
  bool keep_distance = true;
  bool keep_viewpoint = false;
  double viewpoint_gain = kViewpointGain;  // [0, 1]; anything else counts as 0
  bool aim_at_subject = false;
  bool steady_distance = false;
  bool pass_over = false;
  bool hold_line = false;
  bool retreat_only = false;
  bool hold_orbit = false;
  bool reacquire = true;
  double pace_m_s = 0.0;
  double approach_gain = 0.0;  // (0, 1); anything else leaves the ray search's distance
  bool tight_framing = false;
};
// The approach (approach_gain above; film/app/README.md, "Per-style rules", has the measurements):
// a quarter of the distance error per waypoint, damped against the drone's velocity lag.
inline constexpr double kFollowApproachGain = 0.25;
inline constexpr double kTightFramingGain = 0.8;
inline constexpr double kTightFramingDeadBandRad = 0.05;
inline constexpr double kAimGain = 0.3;
// Outside the supervisor's keep-out (SafetyLimits: 3 m, 2 m above the head) with a margin, so that
// the planner, not the supervisor, decides the pass.
inline constexpr double kPassOverRadius_m = 3.5;
inline constexpr double kPassOverClearance_m = 2.5;
inline constexpr double kSteadyFraming = 0.9;
// The median speed of the fly-by demos the flights were tuned on (1.7-5.7 m/s); 3 and 5 m/s
// flew worse (film/app/README.md, "Per-style rules").
inline constexpr double kFlyByPace = 4.0;
// The fly-by line's aim and pace (hold_line, pace_m_s above; film/app/README.md has the tuning).
inline constexpr double kFlyByPassAt = 0.5;           // of the segment's duration
inline constexpr double kFlyByMaxMissRatio = 0.2;     // of the distance to the pass point
inline constexpr double kFlyByMinMiss_m = 4.0;        // the demos' smallest side distance
inline constexpr double kFlyByReaimUntilS = 2.0;
inline constexpr double kFlyByMaxReaimRad = 0.2618;   // 15 degrees
inline constexpr double kFlyByMinPace = 0.5;

// The line a fly-by holds (PlanRules::hold_line), kept by the caller for one segment: unset at the
// segment's start, set by plan_next_waypoint() at the first waypoint that moves horizontally and
// re-aimed by it until the pass. The caller fills in the two inputs before each call.
struct HeldLine {
  bool set = false;
  Vec3 direction{};        // horizontal unit vector
  Vec3 first_direction{};  // as fixed at the first moving step, before any re-aiming
  double miss_m = 0.0;     // signed: > 0 passes with the subject on the line's left
  // Inputs: the time until the segment's pass (kFlyByPassAt; <= 0 once it is due) and the subject
  // filter's velocity. Non-finite values count as 0.
  double pass_in_s = 0.0;
  Vec3 subject_velocity_m_s{};
};

// The circle an orbit holds (PlanRules::hold_orbit), kept by the caller for one segment like HeldLine:
// unset at the segment's start, set by plan_next_waypoint() at the first waypoint that moves
// horizontally.
struct HeldOrbit {
  bool set = false;
  double radius_m = 0.0;   // horizontal, about the subject
  double height_m = 0.0;   // that first waypoint's height, held
  double sense = 1.0;      // +1 counter-clockwise seen from above, -1 clockwise
  double rate_rad_s = 0.0;
  // Input: the segment's duration (the circle sweeps at least kOrbitMinSweepRad in it). Non-finite
  // or <= 0 counts as no minimum.
  double segment_s = 0.0;
};
// The orbit's rate and its limits (hold_orbit above; film/app/README.md has the tuning).
inline constexpr double kOrbitRate = 0.3;           // rad/s
inline constexpr double kOrbitMinSweepRad = 1.92;   // 110 degrees in a segment
inline constexpr double kOrbitMaxSpeed = 5.0;       // m/s round the circle
inline constexpr double kOrbitMinRadius_m = 4.0;    // outside the supervisor's 3 m keep-out
inline constexpr double kOrbitMaxRadius_m = 100.0;  // the geofence's radius

// The demo's viewpoint for keep_viewpoint. phi is as in the style file: subject heading -
// bearing(subject -> camera); 0 is seen from the front.
struct Viewpoint {
  double subject_heading_rad = 0.0;
  double phi_rad = 0.0;
};

// The next waypoint: plan_waypoint() along the action (or, before the first action, hold the
// current position), within rules.pace_m_s (slower before a held line's pass), then, once there is
// an action, the held line (rules.hold_line, with `line`), the held orbit (rules.hold_orbit, with
// `orbit`), distance keeping (rules.keep_distance), the damped approach (rules.approach_gain),
// viewpoint keeping (rules.keep_viewpoint), aiming (rules.aim_at_subject), passing over
// (rules.pass_over) and retreating (rules.retreat_only), then the framing assist: `gain` of the
// subject's bearing and elevation error beyond the dead band is corrected (once there is an action
// config.framing_gain beyond config.framing_dead_band_rad, or with rules.tight_framing
// kTightFramingGain beyond kTightFramingDeadBandRad; before it a gain of 1). Before the first action
// the assist always runs; with rules.framing_assist false it does not once there is an action. A
// subject that is not seen this frame (`subject_seen` false) with rules.reacquire is planned for as
// before the first action.
// `subject_centre_m` is the predicted centre of the subject at the waypoint's due time.
// `viewpoint` (with rules.keep_viewpoint, once there is an action) is null when the subject's
// heading or the demo's viewpoint is unknown; `line` (`orbit`) null means no line (circle) is held.
// `subject_velocity_m_s` (the subject filter's; null or non-finite: unknown, taken as standing
// still) is what rules.approach_gain feeds forward.
Waypoint plan_next_waypoint(const FilmConfig& config, const PlannerConfig& planner, const CameraPose& pose,
                            Vec3 subject_centre_m, const Action* action, PlanRules rules = {},
                            const Viewpoint* viewpoint = nullptr, HeldLine* line = nullptr, bool subject_seen = true,
                            HeldOrbit* orbit = nullptr, const Vec3* subject_velocity_m_s = nullptr);

// The on-screen height the planner flies for the network's s: within the range the demo's subject
// took (style file framing_range, 10th..90th percentile, widened by 15 %), or within 15 % of its
// median where the file has no range; with rules.steady_distance within kSteadyFraming of the
// median. An s loop that drifts would otherwise fly off or close in. A segment without framing
// leaves s as it is.
double within_demo_framing(const StyleSegment& segment, PlanRules rules, double s);

// The rules of a segment of this style (film/app/README.md, "Framing").
PlanRules plan_rules_for(Style style);

// A fly-through's subject is behind it after the pass, and the supervisor ends the shot after 5 s
// without it, so in a mixed demo the segments after a fly-through were never flown. With segments
// still to fly, a segment without reacquire (a fly-through) looks for a subject lost for
// kLookBackAfterS (its last seconds then turn, against its style, to save the rest of the shot);
// the last segment keeps its rules.
inline constexpr double kLookBackAfterS = 3.0;
PlanRules look_back_if_more_to_fly(PlanRules rules, bool segments_after, double subject_lost_s);

}  // namespace imitfilm::film::app
