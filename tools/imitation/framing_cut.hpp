#pragma once
// Where exactly a demo's shot changes, near a cut that the segmentation (demo_segmentation.hpp)
// placed only roughly. The style network judges snippets of 2 s, one a second, and needs several
// of them before it is sure of a style, so its cuts land seconds from the truth (median 3.7 s on
// the tuning set). Each shot, though, frames its subject in a place of its own on screen, so the
// frame where the subject's on-screen position changes most is where one shot hands over to the
// next. The cut is moved, within
// `search_frames`, to the frame that best splits the subject's position in the `window_frames`
// before it from that in the `window_frames` after it (the largest between-window difference of
// the means, weighted as a two-sample statistic). The motion field's statistics (pan, tilt,
// zoom, roll, parallax) and the subject's size and orientation were tried as well and placed the
// cut worse (tools/imitation/README.md, "Mixed demos"). The same statistic also pays towards a
// cut where the network's verdicts on the two sides differ (framing_change_scores).

#include <cstddef>
#include <vector>

namespace imitfilm::imitation {

struct FramingCutParams {
  // Chosen on the tuning set (mixed seeds 600-629 and the closed loop's 500-504) and checked on
  // seeds 630-659, which no parameter was chosen on (tools/imitation/README.md).
  std::size_t search_frames = 12;  // how far (frames) the cut may move each way; 0: off
  std::size_t window_frames = 12;  // the frames compared on each side of a candidate
};

// fg: frames x 6 foreground features (film/features/features.hpp). A frame where the subject is
// lost holds the position (0, 0) there and counts as it is: a subject leaving the picture (a
// fly-through passing over it) is a change of framing too (leaving such frames out found 2 fewer
// of the tuning set's 57 boundaries within 1 s). Returns the frame, in [lo + 1, hi] and within
// `search_frames` of `cut`, where the shot changes; `cut` itself where that range is empty. Windows
// never reach before `lo` or after `hi`. Throws std::invalid_argument when fg holds fewer than
// `frames` frames, lo >= hi or hi >= frames.
std::size_t refine_cut_by_framing(const std::vector<float>& fg, std::size_t frames, std::size_t cut, std::size_t lo,
                                  std::size_t hi, const FramingCutParams& params = {});

// How strongly the framing changes at each frame of `at`: the statistic the move above maximises,
// the subject's position in the `window_frames` before the frame against those from it on (windows
// within the demo), in squared median absolute deviations; 0 at frame 0 or past the last frame. The
// segmentation's cut bonus reads it (demo_segmentation.hpp). The position scales are computed once
// for all frames. Throws std::invalid_argument when fg holds fewer than `frames` frames or frames < 2.
std::vector<double> framing_change_scores(const std::vector<float>& fg, std::size_t frames,
                                          const std::vector<std::size_t>& at, const FramingCutParams& params = {});

}  // namespace imitfilm::imitation
