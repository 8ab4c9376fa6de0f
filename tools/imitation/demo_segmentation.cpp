#include "tools/imitation/demo_segmentation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace imitfilm::imitation {

namespace {
constexpr int kStyles = 5;
constexpr double kNone = -std::numeric_limits<double>::infinity();

int verdict(const std::array<double, kStyles>& log_p) {
  int best = 0;
  for (int c = 1; c < kStyles; ++c) best = log_p[c] > log_p[best] ? c : best;
  return best;
}

// What a cut before snippet i gains from the framing evidence (0 everywhere without it). The gate:
// a framing change inside one shot (a fly-by's subject crossing the picture) must not cut a demo
// whose network verdict is the same on both sides; with it, single-style demos are cut no more often.
std::vector<double> framing_bonus(const PrefixTable& t, const ChangePointParams& params,
                                  const std::vector<double>* framing_score) {
  std::vector<double> bonus(t.n, 0.0);
  if (framing_score == nullptr || params.framing_per_unit <= 0.0) return bonus;
  const std::size_t g = params.framing_gate;
  for (std::size_t i = 1; i < t.n; ++i) {  // bounded: n snippets
    const double score = (*framing_score)[i];
    if (!std::isfinite(score) || score <= params.framing_threshold) continue;
    if (g > 0 && (i < g || i + g > t.n || verdict(t.at(i - g, i - 1)) == verdict(t.at(i, i + g - 1)))) continue;
    bonus[i] = std::min(params.framing_cap, params.framing_per_unit * (score - params.framing_threshold));
  }
  return bonus;
}
}  // namespace

DemoSegmentation segment_by_change_points(const PrefixTable& t, const ChangePointParams& params,
                                          const std::vector<double>* framing_score) {
  const std::size_t n = t.n;
  if (n == 0 || t.log_p.size() != n * n) throw std::invalid_argument("segmentation: the prefix table is not n x n");
  if (framing_score != nullptr && framing_score->size() != n) {
    throw std::invalid_argument("segmentation: the framing score is not one per snippet");
  }
  const std::vector<double> bonus = framing_bonus(t, params, framing_score);
  // A demo too short for two segments is one segment.
  const std::size_t min_len = std::max<std::size_t>(1, params.min_snippets);
  const double min_log_p = params.min_probability > 0.0 ? std::log(std::min(params.min_probability, 1.0)) : kNone;

  // best[j][c]: the best segmentation of snippets [0, j) whose last segment has style c.
  std::vector<std::array<double, kStyles>> best(n + 1);
  std::vector<std::array<std::size_t, kStyles>> from_start(n + 1);
  std::vector<std::array<int, kStyles>> from_style(n + 1);
  for (auto& b : best) b.fill(kNone);
  for (std::size_t i = 0; i < n; ++i) {
    // The best way to have ended a segment at i with a style other than c (i = 0: nothing before).
    std::array<double, kStyles> before{};
    std::array<int, kStyles> before_style{};
    for (int c = 0; c < kStyles; ++c) {
      before[c] = i == 0 ? 0.0 : kNone;
      before_style[c] = -1;
      if (i == 0) continue;
      for (int p = 0; p < kStyles; ++p) {
        if (p != c && best[i][p] - params.cut_penalty + bonus[i] > before[c]) {
          before[c] = best[i][p] - params.cut_penalty + bonus[i];
          before_style[c] = p;
        }
      }
    }
    for (std::size_t k = i; k < n; ++k) {  // bounded: n snippets
      const auto& lp = t.at(i, k);
      const std::size_t j = k + 1;
      const bool long_enough = j - i >= min_len || (i == 0 && j == n);
      if (!long_enough) continue;
      for (int c = 0; c < kStyles; ++c) {
        if (before[c] == kNone) continue;
        // One of several segments is one the network can name (the whole demo always counts; with
        // the rule off, a non-finite entry is scored as very unlikely below, as before).
        if (min_log_p > kNone && !(i == 0 && j == n) && !(lp[c] >= min_log_p)) continue;
        const double s = before[c] + static_cast<double>(j - i) * (std::isfinite(lp[c]) ? lp[c] : -1e3);
        if (s > best[j][c]) {
          best[j][c] = s;
          from_start[j][c] = i;
          from_style[j][c] = before_style[c];
        }
      }
    }
  }
  int c = 0;
  for (int k = 1; k < kStyles; ++k) c = best[n][k] > best[n][c] ? k : c;
  DemoSegmentation out;
  std::size_t j = n;
  for (std::size_t guard = 0; guard <= n && j > 0 && c >= 0; ++guard) {  // bounded: one step per segment
    const std::size_t i = from_start[j][c];
    out.starts.push_back(i);
    out.styles.push_back(c);
    const int prev = from_style[j][c];
    j = i;
    c = prev;
  }
  std::reverse(out.starts.begin(), out.starts.end());
  std::reverse(out.styles.begin(), out.styles.end());
  // Where exactly: the whole-segment scores know which styles follow each other but place the cut
  // only roughly (a segment's classification hardly changes when a snippet moves to its
  // neighbour). Each cut is moved, within `refine_snippets`, to where the local evidence (the
  // network over the window [k - h, k + h] around each snippet) of the style before and the style
  // after switches best.
  if (params.refine_snippets > 0) {
    const std::size_t h = params.local_half_window;
    auto local = [&](std::size_t k, int style) {
      const std::size_t a = k >= h ? k - h : 0;
      const std::size_t b = k + h < n ? k + h : n - 1;
      const double v = t.at(a, b)[static_cast<std::size_t>(style)];
      return std::isfinite(v) ? v : -1e3;
    };
    for (std::size_t s = 1; s < out.starts.size(); ++s) {
      const std::size_t lo_bound = out.starts[s - 1] + 1;
      const std::size_t hi_bound = s + 1 < out.starts.size() ? out.starts[s + 1] - 1 : n - 1;
      const std::size_t c0 = out.starts[s];
      const std::size_t lo = std::max(lo_bound, c0 >= params.refine_snippets ? c0 - params.refine_snippets : 0);
      const std::size_t hi = std::min(hi_bound, c0 + params.refine_snippets);
      double best_score = kNone;
      std::size_t best_cut = c0;
      for (std::size_t cut = lo; cut <= hi; ++cut) {  // bounded: 2 refine_snippets + 1 candidates
        double score = 0.0;
        for (std::size_t k = lo - 1; k <= hi; ++k) score += local(k, k < cut ? out.styles[s - 1] : out.styles[s]);
        if (score > best_score) {
          best_score = score;
          best_cut = cut;
        }
      }
      out.starts[s] = best_cut;
    }
  }
  return out;
}

}  // namespace imitfilm::imitation
