// IMT-050..IMT-054: the demo segmentation (tools/imitation/demo_segmentation.hpp) on synthetic
// probability tables, where the right answer is known by construction.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tools/imitation/demo_segmentation.hpp"

namespace imitfilm::imitation {
namespace {

// A demo whose snippet k truly has style truth[k]; the "network" over [i, k] is sure (p = sure) of
// the style that holds the majority of the run, and spreads the rest evenly (a run with a style
// change in it is less sure: mixed runs get p = sure * majority share).
PrefixTable synthetic(const std::vector<int>& truth, double sure = 0.9) {
  PrefixTable t;
  t.n = truth.size();
  t.log_p.assign(t.n * t.n, {});
  for (std::size_t i = 0; i < t.n; ++i) {
    for (std::size_t k = i; k < t.n; ++k) {
      int count[5] = {0, 0, 0, 0, 0};
      for (std::size_t j = i; j <= k; ++j) ++count[truth[j]];
      int best = 0;
      for (int c = 1; c < 5; ++c) best = count[c] > count[best] ? c : best;
      const double share = static_cast<double>(count[best]) / static_cast<double>(k - i + 1);
      const double p = sure * share;
      for (int c = 0; c < 5; ++c) t.log_p[i * t.n + k][static_cast<std::size_t>(c)] = std::log(c == best ? p : (1.0 - p) / 4.0);
    }
  }
  return t;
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

}  // namespace
}  // namespace imitfilm::imitation
