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

// What the planner adds to the ray search of DESIGN.md section 7 in one segment. Both are ours:
// the framing assist keeps the subject in the picture against the drift of an open-loop w, and
// distance keeping closes a distance that moving along v cannot reach (an orbit around a subject
// that walks away). A fly-through segment turns both off (vision_tasks.cpp): its camera passes the
// subject without rotating (DESIGN.md section 10), and the ray search alone flies it on along v,
// past and over the subject, where distance keeping pulled it back to the near side.
struct PlanRules {
  bool framing_assist = true;
  bool keep_distance = true;
};

// The next waypoint: plan_waypoint() along the action (or, before the first action, hold the
// current position), then, once there is an action, distance keeping (rules.keep_distance), then the
// framing assist: `gain` (config.framing_gain once there is an action, 1 before) of the subject's
// bearing and elevation error beyond the dead band is corrected; before the first action it always
// runs, with rules.framing_assist false it does not once there is an action.
// `subject_centre_m` is the predicted centre of the subject at the waypoint's due time.
Waypoint plan_next_waypoint(const FilmConfig& config, const PlannerConfig& planner, const CameraPose& pose,
                            Vec3 subject_centre_m, const Action* action, PlanRules rules = {});

// The rules of a segment of this style (film/app/README.md, "Framing").
PlanRules plan_rules_for(Style style);

}  // namespace imitfilm::film::app
