#pragma once
// Why a single-style closed-loop flight failed, for the person reading the evaluation
// (tools/imitation/README.md, "Why a flight failed"). The closed loop judges a flight by its footage
// and its trajectory (capture_eval.hpp); when it fails, the cause is one of three, and each asks for
// different work:
//   - the demo was misread: the flight imitated a style the demo does not have (cut into several,
//     or named wrong), so the reading, not the flying, is to blame;
//   - the scene hid the subject: a building stood between camera and subject for a tenth or more of
//     a flown segment's judged frames (sim hidden_by_scene), which no framing can undo;
//   - the tracker lost the subject: read right, not hidden, but for a tenth or more of the frames
//     the subject was in the picture and the runtime's tracker had lost it (the supervisor then
//     hovers: DESIGN.md section 7);
//   - not reached: the shot ended (the supervisor: DESIGN.md section 7) before the segment had
//     frames enough to judge;
//   - the flight: the demo was read right and the subject in view and tracked, yet the footage or
//     the trajectory is not the style.
// A description, never a verdict: the judged result is capture_eval's alone.

#include <string>
#include <vector>

#include "tools/imitation/capture_eval.hpp"

namespace imitfilm::imitation {

enum class FailureCause { kNone, kDemoMisread, kNotReached, kSceneHidSubject, kTrackerLostSubject, kFlight };
const char* to_string(FailureCause c);

// The share of a segment's judged frames with the subject hidden by the scene (or lost by the
// tracker while in view) from which that is named as the cause: below it, a short loss a flight
// rides out.
inline constexpr double kLostSubjectFraction = 0.1;

struct FlightDiagnosis {
  FailureCause cause = FailureCause::kNone;
  std::string read_as;           // the demo's segments as read, "follow + fly-by"
  std::string captured_as;       // the flown segments' captured styles, "orbiting" ("none": not reached)
  std::string geometric_failed;  // the geometric measures that failed, over every segment, "framed_fraction"
  double hidden_by_scene = 0.0;  // the largest share over the segments (SegmentVerdict::hidden_by_scene)
  double lost_in_view = 0.0;     // the same for SegmentVerdict::lost_in_view
};

// `true_style`: the demo's one style (sim::Style order); `segments`: the flight's verdicts, one per
// segment of the demo as read (their demo_style is the style read). Passed means the footage of
// every segment is captured as `true_style` and every segment passes the geometric judge; no
// segments at all (nothing flown) is not reached.
FlightDiagnosis diagnose_single_style_flight(int true_style, const std::vector<SegmentVerdict>& segments);

// One true segment of a mixed demo, judged as the closed loop counts it: by the flown segment that
// imitates the demo at the true segment's middle (`flown`; its demo_style is the style read there),
// nullptr where there is none.
FlightDiagnosis diagnose_mixed_segment(int true_style, const SegmentVerdict* flown);

}  // namespace imitfilm::imitation
