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
}  // namespace

std::size_t refine_cut_by_framing(const std::vector<float>& fg, std::size_t frames, std::size_t cut, std::size_t lo,
                                  std::size_t hi, const FramingCutParams& params) {
  if (fg.size() < frames * kFg || lo >= hi || hi >= frames) {
    throw std::invalid_argument("framing cut: fewer features than frames, or an empty range");
  }
  if (params.search_frames == 0 || params.window_frames == 0) return cut;
  const std::array<std::size_t, 2> dims{kCentreX, kCentreY};
  std::array<double, 2> inv_scale{};
  for (std::size_t d = 0; d < dims.size(); ++d) {
    const double s = robust_scale(fg, frames, dims[d]);
    inv_scale[d] = s > 1e-6 ? 1.0 / s : 0.0;  // a value that never moves says nothing
  }
  const std::size_t first = std::max(lo + 1, cut >= params.search_frames ? cut - params.search_frames : 0);
  const std::size_t last = std::min(hi, cut + params.search_frames);
  std::size_t best = cut;
  double best_score = -1.0;
  for (std::size_t f = first; f <= last; ++f) {  // bounded: 2 search_frames + 1 candidates
    const std::size_t l0 = f >= lo + params.window_frames ? f - params.window_frames : lo;
    const std::size_t r1 = std::min(f + params.window_frames, hi + 1);  // exclusive
    std::array<double, 2> sum_l{}, sum_r{};
    for (std::size_t i = l0; i < r1; ++i) {  // bounded: 2 window_frames frames
      auto& sum = i < f ? sum_l : sum_r;
      for (std::size_t d = 0; d < dims.size(); ++d) sum[d] += fg[i * kFg + dims[d]] * inv_scale[d];
    }
    const double nl = static_cast<double>(f - l0), nr = static_cast<double>(r1 - f);
    double score = 0.0;
    for (std::size_t d = 0; d < dims.size(); ++d) {
      const double diff = sum_l[d] / nl - sum_r[d] / nr;
      score += diff * diff;
    }
    score *= nl * nr / (nl + nr);
    if (score > best_score) {
      best_score = score;
      best = f;
    }
  }
  return best;
}

}  // namespace imitfilm::imitation
