#pragma once
// How a flight's footage is judged (tools/imitation/README.md, "Judging a flight"):
//   - classified: the footage of each imitated segment goes through the very procedure that
//     classified the demo (features from the captured frames and the flown ground truth, the
//     shipped style network), and its style is compared with the demo segment's;
//   - judged geometrically: the simulator's style tests (sim/stylecheck), a judge independent of
//     our network, on the flown trajectory of each segment;
//   - the runtime's own live self-check (the style network on the flight's snippet embeddings).
// The first kSpinUpS seconds of a flight are the aircraft waiting for its first snippet (the
// network needs 8 frames): they are flown but not judged.

#include <string>
#include <vector>

#include "sim/stylecheck/style_check.hpp"
#include "tools/imitation/imitation_flight.hpp"
#include "tools/imitation/style_extract.hpp"

namespace imitfilm::imitation {

inline constexpr double kSpinUpS = 2.0;

struct SegmentVerdict {
  int demo_style = 0;
  double start_s = 0.0, duration_s = 0.0;
  int frames = 0;
  int captured_style = -1;        // the style network on the segment's footage
  double captured_probability = 0.0;
  double agreement = 0.0;          // fraction of the segment's snippets classified as demo_style
  double live_agreement = 0.0;     // the same, from the runtime's live self-check
  int live_snippets = 0;
  bool geometric_pass = false;
  std::string geometric_summary;
  std::vector<std::string> geometric_failed;  // the names of the geometric measures that failed
  // Of the segment's judged frames, those in which the scene hid the subject from the camera (a
  // building between them: sim hidden_by_scene). Not a verdict: it tells a reader of a failed flight
  // whether the scene, rather than the reading or the flying, lost the subject.
  double hidden_by_scene = 0.0;
  // Of the same frames, those in which the subject was in view (visible in the picture) but the
  // runtime's tracker had lost it: the flight's own loss of the subject (too small to track, say).
  double lost_in_view = 0.0;
};

struct CaptureVerdict {
  std::vector<SegmentVerdict> segments;
  StyleExtraction whole;           // the whole flight's footage with the 0.6 cut rule
  bool classified_ok = false;      // every segment's captured style is its demo style
  bool geometric_ok = false;       // every segment passes the geometric judge
};

// `label_styles` (optional, one per demo segment): judge the flown trajectory geometrically against
// these (the demo's true styles, in an evaluation) instead of the styles the network read from it.
CaptureVerdict judge_capture(const FlightResult& flight, const film::StyleFile& demo,
                             const sim::StyleCheckThresholds& thresholds = {}, const std::vector<int>* label_styles = nullptr);

// The thresholds the geometric judge holds a flown trajectory to (tools/imitation/README.md): the
// generator's tests (sim/stylecheck) are exact for synthetic shots; a flown one has lag, wind and
// a tracker in the loop, so its tolerances are wider and written down there.
sim::StyleCheckThresholds flown_thresholds();

}  // namespace imitfilm::imitation
