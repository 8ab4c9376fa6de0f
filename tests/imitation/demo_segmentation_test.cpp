// IMT-050..IMT-054, IMT-059: the demo segmentation (tools/imitation/demo_segmentation.hpp) on synthetic
// probability tables, where the right answer is known by construction.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tools/imitation/demo_segmentation.hpp"

namespace imitfilm::imitation {
namespace {

// A demo whose snippet k truly has style truth[k]; the "network" over [i, k] names the style that
// holds the majority of the run (ties to the earlier style) with p = p_of(majority share) and
// spreads the rest evenly.
template <typename POf>
PrefixTable table_of(const std::vector<int>& truth, POf p_of) {
  PrefixTable t;
  t.n = truth.size();
  t.log_p.assign(t.n * t.n, {});
  for (std::size_t i = 0; i < t.n; ++i) {
    for (std::size_t k = i; k < t.n; ++k) {
      int count[5] = {0, 0, 0, 0, 0};
      for (std::size_t j = i; j <= k; ++j) ++count[truth[j]];
      int best = 0;
      for (int c = 1; c < 5; ++c) best = count[c] > count[best] ? c : best;
      const double p = p_of(static_cast<double>(count[best]) / static_cast<double>(k - i + 1));
      for (int c = 0; c < 5; ++c) t.log_p[i * t.n + k][static_cast<std::size_t>(c)] = std::log(c == best ? p : (1.0 - p) / 4.0);
    }
  }
  return t;
}

// Sure (p = sure) of a run of one style; a run with a style change in it is less sure (p = sure x
// majority share).
PrefixTable synthetic(const std::vector<int>& truth, double sure = 0.9) {
  return table_of(truth, [sure](double share) { return sure * share; });
}

// A network just short of paying for a cut: runs of one style p = 0.63, runs across the change
// 0.61 for their majority (the whole demo scores 20 log 0.61 = -9.89, cut at 10: 20 log 0.63 - 3 =
// -12.24).
PrefixTable hesitant(const std::vector<int>& truth) {
  return table_of(truth, [](double share) { return share == 1.0 ? 0.63 : 0.61; });
}

TEST(DemoSegmentation, IMT050_OneStyleIsOneSegment) {
  const DemoSegmentation s = segment_by_change_points(synthetic(std::vector<int>(20, 3)));
  ASSERT_EQ(s.starts.size(), 1u);
  EXPECT_EQ(s.starts[0], 0u);
  EXPECT_EQ(s.styles[0], 3);
}

TEST(DemoSegmentation, IMT051_ThreeStylesAreCutWhereTheyChange) {
  std::vector<int> truth;
  for (int k = 0; k < 10; ++k) truth.push_back(1);
  for (int k = 0; k < 12; ++k) truth.push_back(0);
  for (int k = 0; k < 9; ++k) truth.push_back(4);
  const DemoSegmentation s = segment_by_change_points(synthetic(truth));
  ASSERT_EQ(s.starts.size(), 3u);
  EXPECT_EQ(s.starts[0], 0u);
  EXPECT_EQ(s.starts[1], 10u);
  EXPECT_EQ(s.starts[2], 22u);
  EXPECT_EQ(s.styles[0], 1);
  EXPECT_EQ(s.styles[1], 0);
  EXPECT_EQ(s.styles[2], 4);
}

TEST(DemoSegmentation, IMT052_NoSegmentShorterThanTheMinimumAndNeighboursDiffer) {
  // A 2-snippet blip of another style inside a long one is not a segment of its own.
  std::vector<int> truth(24, 2);
  truth[11] = truth[12] = 0;
  ChangePointParams p;
  p.refine_snippets = 0;
  const DemoSegmentation s = segment_by_change_points(synthetic(truth), p);
  ASSERT_FALSE(s.starts.empty());
  for (std::size_t i = 0; i < s.starts.size(); ++i) {
    const std::size_t end = i + 1 < s.starts.size() ? s.starts[i + 1] : truth.size();
    EXPECT_GE(end - s.starts[i], p.min_snippets);
    if (i > 0) {
      EXPECT_NE(s.styles[i], s.styles[i - 1]);
    }
  }
}

// A cut demo's segments must each be named with at least min_probability: two styles the network is
// unsure of (p 0.5 within each half) are not cut, although the cut gains far more than its penalty;
// without the rule, or with sure halves, they are.
TEST(DemoSegmentation, IMT054_EverySegmentOfACutDemoIsOneTheNetworkCanName) {
  std::vector<int> truth(10, 1);
  for (int k = 0; k < 10; ++k) truth.push_back(3);
  ChangePointParams p;
  ASSERT_DOUBLE_EQ(p.min_probability, 0.6);
  const DemoSegmentation unsure = segment_by_change_points(synthetic(truth, 0.5), p);
  EXPECT_EQ(unsure.starts.size(), 1u);
  const DemoSegmentation sure = segment_by_change_points(synthetic(truth, 0.9), p);
  ASSERT_EQ(sure.starts.size(), 2u);
  EXPECT_EQ(sure.starts[1], 10u);
  p.min_probability = 0.0;
  const DemoSegmentation off = segment_by_change_points(synthetic(truth, 0.5), p);
  ASSERT_EQ(off.starts.size(), 2u);
  EXPECT_EQ(off.styles[0], 1);
  EXPECT_EQ(off.styles[1], 3);
  // The whole demo stays one segment even when the network is unsure of it.
  const DemoSegmentation one = segment_by_change_points(synthetic(std::vector<int>(20, 2), 0.3));
  ASSERT_EQ(one.starts.size(), 1u);
  EXPECT_EQ(one.styles[0], 2);
}

TEST(DemoSegmentation, IMT053_ShortDemoAndBadTables) {
  // Shorter than a minimum segment: one segment, still labelled.
  const DemoSegmentation s = segment_by_change_points(synthetic({4, 4}));
  ASSERT_EQ(s.starts.size(), 1u);
  EXPECT_EQ(s.styles[0], 4);
  PrefixTable empty;
  EXPECT_THROW(segment_by_change_points(empty), std::invalid_argument);
  PrefixTable wrong = synthetic({1, 1, 1});
  wrong.log_p.pop_back();
  EXPECT_THROW(segment_by_change_points(wrong), std::invalid_argument);
  // Non-finite entries count as "very unlikely", never as a crash or a NaN verdict.
  PrefixTable nan = synthetic(std::vector<int>(8, 1));
  nan.log_p[0][1] = std::nan("");
  const DemoSegmentation sn = segment_by_change_points(nan);
  ASSERT_FALSE(sn.starts.empty());
  EXPECT_EQ(sn.starts[0], 0u);
}

// The framing evidence pays for a cut the network alone does not, where the network reads the
// snippets on its two sides as different styles, and nowhere else.
TEST(DemoSegmentation, IMT059_AFramingChangeCutsWhereTheVerdictsOnItsSidesDiffer) {
  std::vector<int> truth(10, 0);
  for (int k = 0; k < 10; ++k) truth.push_back(3);
  const PrefixTable t = hesitant(truth);
  ChangePointParams p;
  ASSERT_EQ(segment_by_change_points(t, p).starts.size(), 1u);  // the network alone: one segment
  std::vector<double> score(truth.size(), 0.0);
  score[10] = 100.0;  // bonus min(6, 0.2 x 50) = 6
  const DemoSegmentation at_change = segment_by_change_points(t, p, &score);
  ASSERT_EQ(at_change.starts.size(), 2u);
  EXPECT_EQ(at_change.starts[1], 10u);
  EXPECT_EQ(at_change.styles[0], 0);
  EXPECT_EQ(at_change.styles[1], 3);
  // Below the threshold it says nothing.
  score[10] = 60.0;  // bonus 2: not enough
  EXPECT_EQ(segment_by_change_points(t, p, &score).starts.size(), 1u);
  // A framing change inside the first style (both sides read style 0) is gated off; without the
  // gate it would cut the demo there (the refinement then moves that cut as far towards the change
  // as it may, to snippet 9).
  score.assign(truth.size(), 0.0);
  score[7] = 100.0;
  EXPECT_EQ(segment_by_change_points(t, p, &score).starts.size(), 1u);
  ChangePointParams no_gate = p;
  no_gate.framing_gate = 0;
  const DemoSegmentation ungated = segment_by_change_points(t, no_gate, &score);
  ASSERT_EQ(ungated.starts.size(), 2u);
  EXPECT_EQ(ungated.starts[1], 9u);
  // Off, non-finite scores, and a score of the wrong length.
  ChangePointParams off = p;
  off.framing_per_unit = 0.0;
  score.assign(truth.size(), 0.0);
  score[10] = 100.0;
  EXPECT_EQ(segment_by_change_points(t, off, &score).starts.size(), 1u);
  score[10] = std::nan("");
  EXPECT_EQ(segment_by_change_points(t, p, &score).starts.size(), 1u);
  score.pop_back();
  EXPECT_THROW(segment_by_change_points(t, p, &score), std::invalid_argument);
}

}  // namespace
}  // namespace imitfilm::imitation
