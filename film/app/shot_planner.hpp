#pragma once
// From the action network's output to the next waypoint, as pure functions (film/app/README.md,
// FAPP-020..FAPP-022): the vision task calls them, and the property test feeds them random, NaN and
// infinite network outputs to show that whatever comes out, the setpoint that leaves the runtime is
// finite and inside the limits.

#include "film/app/film_config.hpp"
#include "film/motion/camera_model.hpp"
#include "film/motion/waypoint_planner.hpp"

namespace imitfilm::film::app {

// The network's raw output (w 3, v 3, s 1) as an Action: non-finite values become 0, w is clamped
// to +-3 rad/s, a v longer than 1 is normalised (a shorter one keeps its length: the training
// labels are zero for a hovering camera), s is clamped to [0, 1].
Action sanitize_action(const float next[7]);

// The next waypoint: plan_waypoint() along the action (or, before the first action, hold the
// current position), then the framing assist: `gain` (config.framing_gain once there is an action,
// 1 before) of the subject's bearing and elevation error beyond the dead band is corrected.
// `subject_centre_m` is the predicted centre of the subject at the waypoint's due time.
// `assist` false: no framing assist once there is an action (a fly-through segment: the camera of a
// fly-through does not turn towards the subject; film/app/README.md, "Framing").
Waypoint plan_next_waypoint(const FilmConfig& config, const PlannerConfig& planner, const CameraPose& pose,
                            Vec3 subject_centre_m, const Action* action, bool assist = true);

}  // namespace imitfilm::film::app
