#pragma once
// The dataset's make-up, from the paper (section 5.1 and the split in 5.2), times a scale K:
//   style        fly-by fly-through follow orbiting super-dolly  total
//   clips            21          42     30       28          25    146
//   seconds         452         976    670      587         533   3218
//   train clips      14          28     20       18          17     97
//   test clips        7          14     10       10           8     49
// every clip 5-50 s long, 4 frames per second. Durations are whole frames; per style they add up to
// exactly K times the paper's seconds.

#include <cstdint>
#include <optional>
#include <vector>

#include "sim/geometry/style.hpp"

namespace imitfilm::sim {

struct PaperStyleCounts {
  Style style;
  int clips, seconds, train_clips, test_clips;
};
inline constexpr PaperStyleCounts kPaperCounts[kStyleCount] = {
    {Style::kFlyBy, 21, 452, 14, 7},
    {Style::kFlyThrough, 42, 976, 28, 14},
    {Style::kFollow, 30, 670, 20, 10},
    {Style::kOrbiting, 28, 587, 18, 10},
    {Style::kSuperDolly, 25, 533, 17, 8},
};
inline constexpr double kDatasetFps = 4.0;
inline constexpr int kMinClipFrames = 20;   // 5 s
inline constexpr int kMaxClipFrames = 200;  // 50 s

enum class Split : std::uint8_t { kTrain = 0, kTest = 1 };
const char* to_string(Split s);

struct PlannedClip {
  int id;                 // 0-based, in plan order
  Style style;
  Split split;
  int frames;             // duration = frames / kDatasetFps
  std::uint64_t seed;     // the clip's own seed, derived from the dataset seed and the id
  // A later shot (train split only, plan_dataset's later_shot_share): the clip's shot is planned
  // from where a lead-in shot of another style leaves the camera, as a mixed demo's later segments
  // are (sim/trajectories/trajectory.hpp, Trajectory::mixed), and the clip starts at the hand-over.
  std::optional<Style> lead_in;
  int lead_in_frames = 0;
  double duration_s() const { return frames / kDatasetFps; }
  double lead_in_s() const { return lead_in_frames / kDatasetFps; }
};

// A later shot's lead-in lasts this long (whole frames, 6-12 s: long enough for its shot to move the
// camera somewhere of its own, as the first segment of a mixed demo does).
inline constexpr int kMinLeadInFrames = 24;
inline constexpr int kMaxLeadInFrames = 48;

// Throws std::invalid_argument for scale < 1 or a later_shot_share outside [0, 1]. A share of the
// train clips (drawn per clip) become later shots; the clips, their styles, durations and seeds are
// the same for every share, and the test split never has later shots (it stays the paper's).
std::vector<PlannedClip> plan_dataset(std::uint64_t seed, int scale, double later_shot_share = 0.0);

}  // namespace imitfilm::sim
