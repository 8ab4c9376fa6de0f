// Dataset make-up (sim/dataset, DS-001..DS-002).
#include <gtest/gtest.h>

#include "sim/dataset/dataset_plan.hpp"

using namespace imitfilm::sim;

// DS-001: the paper's counts, seconds and split, and 5-50 s per clip, at scale 1 and 3.
TEST(SimDatasetPlan, PaperCounts) {
  const int expect_clips[kStyleCount] = {21, 42, 30, 28, 25};
  const int expect_seconds[kStyleCount] = {452, 976, 670, 587, 533};
  const int expect_train[kStyleCount] = {14, 28, 20, 18, 17};
  const int expect_test[kStyleCount] = {7, 14, 10, 10, 8};
  for (int scale : {1, 3}) {
    const auto plan = plan_dataset(9, scale);
    int clips[kStyleCount] = {}, train[kStyleCount] = {}, test[kStyleCount] = {};
    int frames[kStyleCount] = {};
    for (const PlannedClip& c : plan) {
      const int k = static_cast<int>(c.style);
      ++clips[k];
      (c.split == Split::kTrain ? train : test)[k]++;
      frames[k] += c.frames;
      EXPECT_GE(c.duration_s(), 5.0);
      EXPECT_LE(c.duration_s(), 50.0);
    }
    int total_frames = 0;
    for (int k = 0; k < kStyleCount; ++k) {
      EXPECT_EQ(clips[k], expect_clips[k] * scale);
      EXPECT_EQ(train[k], expect_train[k] * scale);
      EXPECT_EQ(test[k], expect_test[k] * scale);
      EXPECT_EQ(frames[k], expect_seconds[k] * 4 * scale);
      total_frames += frames[k];
    }
    EXPECT_EQ(plan.size(), 146u * scale);
    EXPECT_EQ(total_frames, 3218 * 4 * scale);
  }
}

// DS-002: the plan is a function of the seed; durations vary.
TEST(SimDatasetPlan, SeededAndVaried) {
  const auto a = plan_dataset(1, 1), b = plan_dataset(1, 1), c = plan_dataset(2, 1);
  ASSERT_EQ(a.size(), b.size());
  bool same = true, differ = false;
  int lo = 1000, hi = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    same = same && a[i].frames == b[i].frames && a[i].seed == b[i].seed;
    differ = differ || a[i].frames != c[i].frames;
    lo = std::min(lo, a[i].frames), hi = std::max(hi, a[i].frames);
  }
  EXPECT_TRUE(same);
  EXPECT_TRUE(differ);
  EXPECT_GT(hi - lo, 60);  // at least 15 s between the shortest and the longest clip
  EXPECT_THROW(plan_dataset(1, 0), std::invalid_argument);
}

// DS-006: a share of the train clips become later shots (lead-in of another style, 6-12 s); the
// clips themselves (styles, splits, durations, seeds) are the same for every share, and the test
// split never has a later shot.
TEST(SimDatasetPlan, LaterShotsOnlyInTheTrainSplitAndNothingElseMoves) {
  const auto plain = plan_dataset(1, 1), later = plan_dataset(1, 1, 0.5), all = plan_dataset(1, 1, 1.0);
  ASSERT_EQ(plain.size(), later.size());
  int n_later = 0, n_train = 0;
  for (std::size_t i = 0; i < plain.size(); ++i) {
    EXPECT_FALSE(plain[i].lead_in.has_value());
    EXPECT_EQ(later[i].style, plain[i].style);
    EXPECT_EQ(later[i].split, plain[i].split);
    EXPECT_EQ(later[i].frames, plain[i].frames);
    EXPECT_EQ(later[i].seed, plain[i].seed);
    n_train += plain[i].split == Split::kTrain ? 1 : 0;
    EXPECT_EQ(all[i].lead_in.has_value(), plain[i].split == Split::kTrain) << "clip " << i;
    if (!later[i].lead_in) continue;
    ++n_later;
    EXPECT_EQ(later[i].split, Split::kTrain);
    EXPECT_NE(*later[i].lead_in, later[i].style);
    EXPECT_GE(later[i].lead_in_s(), 6.0);
    EXPECT_LE(later[i].lead_in_s(), 12.0);
  }
  EXPECT_GT(n_later, n_train / 4);  // 0.5 of 97, drawn per clip
  EXPECT_LT(n_later, 3 * n_train / 4);
  EXPECT_THROW(plan_dataset(1, 1, 1.5), std::invalid_argument);
  EXPECT_THROW(plan_dataset(1, 1, -0.1), std::invalid_argument);
}
