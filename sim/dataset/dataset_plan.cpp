#include "sim/dataset/dataset_plan.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/geometry/rng.hpp"

namespace imitfilm::sim {

const char* to_string(Split s) { return s == Split::kTrain ? "train" : "test"; }

namespace {

// n durations in whole frames within [lo, hi] that sum to exactly `total`.
std::vector<int> split_frames(Rng& rng, int n, int total, int lo, int hi) {
  std::vector<double> x(static_cast<std::size_t>(n));
  // Draws spread over 5-50 s, then scaled (with clamping) to the total.
  for (double& v : x) v = rng.uniform(lo, hi);
  for (int iter = 0; iter < 50; ++iter) {
    double sum = 0;
    for (double v : x) sum += v;
    const double k = total / sum;
    for (double& v : x) v = std::clamp(v * k, static_cast<double>(lo), static_cast<double>(hi));
  }
  std::vector<int> f(x.size());
  int sum = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sum += (f[i] = static_cast<int>(std::lround(x[i])));
  // Whole-frame residual, one frame at a time onto clips that have room.
  for (std::size_t i = 0; sum != total && i < 100000; ++i) {
    int& v = f[i % f.size()];
    if (sum < total && v < hi) ++v, ++sum;
    else if (sum > total && v > lo) --v, --sum;
  }
  if (sum != total) throw std::logic_error("dataset plan: durations cannot add up");
  return f;
}

}  // namespace

std::vector<PlannedClip> plan_dataset(std::uint64_t seed, int scale, double later_shot_share) {
  if (scale < 1) throw std::invalid_argument("dataset scale must be >= 1");
  if (!(later_shot_share >= 0.0 && later_shot_share <= 1.0)) {
    throw std::invalid_argument("the share of later shots must be within 0-1");
  }
  Rng root(seed);
  // Its own stream (not a fork of root, which would move every clip's seed), so that the clips
  // themselves do not depend on the share.
  Rng later(seed ^ 0x4C41544552ull);
  std::vector<PlannedClip> plan;
  int id = 0;
  for (const PaperStyleCounts& c : kPaperCounts) {
    Rng r = root.fork(static_cast<std::uint64_t>(c.style) + 1);
    const int n = c.clips * scale;
    const std::vector<int> frames =
        split_frames(r, n, static_cast<int>(c.seconds * kDatasetFps) * scale, kMinClipFrames, kMaxClipFrames);
    for (int i = 0; i < n; ++i) {
      PlannedClip p;
      p.id = id++;
      p.style = c.style;
      p.split = i < c.train_clips * scale ? Split::kTrain : Split::kTest;
      p.frames = frames[static_cast<std::size_t>(i)];
      p.seed = r.bits();
      // Drawn for every clip, so that one clip's draw does not depend on another's split.
      const bool is_later = later.uniform() < later_shot_share;
      const int other = later.uniform_int(0, kStyleCount - 2);
      const int lead_frames = later.uniform_int(kMinLeadInFrames, kMaxLeadInFrames);
      if (is_later && p.split == Split::kTrain) {
        // One of the four other styles, evenly.
        const int k = other < static_cast<int>(c.style) ? other : other + 1;
        p.lead_in = kAllStyles[k];
        p.lead_in_frames = lead_frames;
      }
      plan.push_back(p);
    }
  }
  return plan;
}

}  // namespace imitfilm::sim
