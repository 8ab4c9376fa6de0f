#include "tools/imitation/framing_cut.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace imitfilm::imitation {

namespace {
constexpr std::size_t kFg = 6;       // values per frame
constexpr std::size_t kCentreX = 0;  // box centre x / image width
constexpr std::size_t kCentreY = 1;  // box centre y / image height

// The median absolute deviation of one value over the demo (a robust scale, so x and y count alike).
double robust_scale(const std::vector<float>& fg, std::size_t frames, std::size_t k) {
  std::vector<double> v(frames);
  for (std::size_t f = 0; f < frames; ++f) v[f] = fg[f * kFg + k];
  const auto mid = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  const double median = *mid;
  for (double& x : v) x = std::fabs(x - median);
  std::nth_element(v.begin(), mid, v.end());
  return 1.4826 * *mid;
}

struct Scales {
  std::array<double, 2> inv{};
};
constexpr std::array<std::size_t, 2> kDims{kCentreX, kCentreY};

Scales position_scales(const std::vector<float>& fg, std::size_t frames) {
  Scales s;
  for (std::size_t d = 0; d < kDims.size(); ++d) {
    const double mad = robust_scale(fg, frames, kDims[d]);
    s.inv[d] = mad > 1e-6 ? 1.0 / mad : 0.0;  // a value that never moves says nothing
  }
  return s;
}

double score_at(const std::vector<float>& fg, const Scales& sc, std::size_t f, std::size_t lo, std::size_t hi,
                std::size_t window) {
  const std::size_t l0 = f >= lo + window ? f - window : lo;
  const std::size_t r1 = std::min(f + window, hi + 1);  // exclusive
  if (l0 >= f || f >= r1) return 0.0;
  std::array<double, 2> sum_l{}, sum_r{};
  for (std::size_t i = l0; i < r1; ++i) {  // bounded: 2 window frames
    auto& sum = i < f ? sum_l : sum_r;
    for (std::size_t d = 0; d < kDims.size(); ++d) sum[d] += fg[i * kFg + kDims[d]] * sc.inv[d];
  }
  const double nl = static_cast<double>(f - l0), nr = static_cast<double>(r1 - f);
  double score = 0.0;
  for (std::size_t d = 0; d < kDims.size(); ++d) {
    const double diff = sum_l[d] / nl - sum_r[d] / nr;
    score += diff * diff;
  }
  return score * nl * nr / (nl + nr);
}

void check(const std::vector<float>& fg, std::size_t frames, std::size_t lo, std::size_t hi) {
  if (fg.size() < frames * kFg || lo >= hi || hi >= frames) {
    throw std::invalid_argument("framing cut: fewer features than frames, or an empty range");
  }
}
}  // namespace

std::vector<double> framing_change_scores(const std::vector<float>& fg, std::size_t frames,
                                          const std::vector<std::size_t>& at, const FramingCutParams& params) {
  check(fg, frames, 0, frames > 0 ? frames - 1 : 0);
  std::vector<double> scores(at.size(), 0.0);
  if (params.window_frames == 0) return scores;
  const Scales sc = position_scales(fg, frames);
  for (std::size_t k = 0; k < at.size(); ++k) {  // bounded: one score per requested frame
    if (at[k] > 0 && at[k] < frames) scores[k] = score_at(fg, sc, at[k], 0, frames - 1, params.window_frames);
  }
  return scores;
}

std::size_t refine_cut_by_framing(const std::vector<float>& fg, std::size_t frames, std::size_t cut, std::size_t lo,
                                  std::size_t hi, const FramingCutParams& params) {
  check(fg, frames, lo, hi);
  if (params.search_frames == 0 || params.window_frames == 0) return cut;
  const Scales sc = position_scales(fg, frames);
  const std::size_t first = std::max(lo + 1, cut >= params.search_frames ? cut - params.search_frames : 0);
  const std::size_t last = std::min(hi, cut + params.search_frames);
  std::size_t best = cut;
  double best_score = -1.0;
  for (std::size_t f = first; f <= last; ++f) {  // bounded: 2 search_frames + 1 candidates
    const double score = score_at(fg, sc, f, lo, hi, params.window_frames);
    if (score > best_score) {
      best_score = score;
      best = f;
    }
  }
  return best;
}

}  // namespace imitfilm::imitation
