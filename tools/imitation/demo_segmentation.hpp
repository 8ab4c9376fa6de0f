#pragma once
// Where a mixed-style demo changes style, found offline over the whole demo (the demo is a recorded
// video: nothing forces a decision snippet by snippet). The style network is run over every run of
// snippets [i, k] (i <= k); a segmentation into runs [s_0 = 0, s_1), [s_1, s_2), ... each labelled
// with one style c scores, per segment [s, e), (e - s) log p_c([s, e - 1]) — the log-likelihood of
// its snippets under the network's verdict on the whole segment, which is the verdict the flight
// imitates (the style feature v of a segment is computed over all of it) — minus a penalty per cut.
// Dynamic programming finds the best segmentation whose segments are at least `min_snippets` long,
// whose neighbours have different styles, and (where there is more than one) each of which the
// network names with probability at least `min_probability`; then each cut is moved to where the
// local evidence switches from the style before to the style after.
//
// Why not the paper's rule alone (cut when the major style's running probability has fallen 0.6
// from its peak, film/style/segmenter.hpp): measured on 30 mixed demos it found 4 of 49 true
// boundaries within 1 s, because the running probability over everything since the last cut falls
// slowly and often never by 0.6; this finds 11 of 49 (tools/imitation/README.md, "Mixed demos").
// A change of framing (framing_cut.hpp) where the network's verdicts on the two sides differ pays
// towards a cut, and style_extract.cpp then moves each cut on to where the framing changes: 30 of
// the 57 boundaries of the tuning set with the closed loop's demos.

#include <array>
#include <cstddef>
#include <vector>

namespace imitfilm::imitation {

// log_p[i * n + k] for i <= k < n: the style network's log-probabilities over snippets [i, k].
struct PrefixTable {
  std::size_t n = 0;
  std::vector<std::array<double, 5>> log_p;
  const std::array<double, 5>& at(std::size_t i, std::size_t k) const { return log_p[i * n + k]; }
};

struct ChangePointParams {
  // Chosen on 30 mixed and 40 single-style demos (seeds 600-629 and 600-607; tools/imitation/README.md);
  // the cut penalty then raised from 1 to 3 because 8 of the closed loop's 100 single-style demos
  // were cut (6 of them orbits), against 4 at 3, for one boundary of 49 on the tuning set.
  std::size_t min_snippets = 4;       // a segment lasts at least this many snippets (1 s apart)
  double cut_penalty = 3.0;           // log-probability a cut must gain
  // Session 9, on the same sets: single-style demos of seeds 100-159 (300) cut 12 -> 7 times and read
  // right 284 -> 287 times; on the tuning set with the closed loop's 5 mixed demos, boundaries,
  // segment styles and exact demos unchanged
  // (0.55: 285 of 300; 0.65: 287, one boundary and two segment styles fewer; 0.7: 288, three and four).
  double min_probability = 0.6;       // each segment of a cut demo, under its style; 0: off
  std::size_t refine_snippets = 2;    // how far (snippets) the refinement may move a cut; 0: off
  std::size_t local_half_window = 1;  // the refinement's local evidence: the network over [k - h, k + h]
  // Session 11, the framing evidence in the cut itself (a shot change that the network alone does
  // not pay a cut for): on the tuning set boundaries within 1 s 25 -> 30 of 57 and segments right at
  // their middle 56 -> 65 of 92; held out (seeds 630-659) 16 -> 21 of 43 and 54 -> 57 of 73; single-style
  // demos (seeds 100-159) unchanged, 287 of 300 read right, 7 cut. Without the gate the tuning set
  // gave 29 and 64 (tools/imitation/README.md). Per unit 0.1-0.4, threshold 30-70, cap 6-10 and
  // gate 2-4 snippets moved the tuning set's boundaries by at most one.
  double framing_threshold = 50.0;    // framing score (squared MADs, framing_cut.hpp) below which it says nothing
  double framing_per_unit = 0.2;      // log-probability per unit of framing score above the threshold
  double framing_cap = 6.0;           // the largest framing bonus of one cut
  std::size_t framing_gate = 3;       // snippets on each side whose verdicts must differ; 0: no gate
};

struct DemoSegmentation {
  std::vector<std::size_t> starts;  // first snippet of each segment; starts[0] = 0
  std::vector<int> styles;          // the style of each segment
};

// Throws std::invalid_argument for a table whose size is not n * n or n == 0, or a framing score
// that is not n long.
// framing_score (optional, n entries): how strongly the subject's on-screen position changes where
// snippet i starts (framing_cut.hpp, framing_change_scores). Where it passes `framing_threshold`
// and the network reads the snippets just before and just after as different styles, a cut there
// gains framing_per_unit x (score - threshold), at most `framing_cap`.
DemoSegmentation segment_by_change_points(const PrefixTable& table, const ChangePointParams& params = {},
                                          const std::vector<double>* framing_score = nullptr);

}  // namespace imitfilm::imitation
