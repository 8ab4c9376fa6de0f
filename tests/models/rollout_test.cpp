// TRN-007's rollout (models/trainer/rollout.hpp): what the flight feeds back, and that a rollout
// feeds the network its own predictions, not the clip's actions.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "models/trainer/rollout.hpp"

namespace {

using namespace imitfilm::models;

TEST(ModelsRollout, FeedBackIsWhatTheFlightsSanitizerMakesOfThePrediction) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float p[7] = {5.0f, -0.5f, nan, 3.0f, 0.0f, 4.0f, 0.9f};
  float a[7];
  trainer::feed_back_action(p, 0.25f, a);
  EXPECT_FLOAT_EQ(a[0], 3.0f);  // w clamped to +-3 rad/s
  EXPECT_FLOAT_EQ(a[1], -0.5f);
  EXPECT_FLOAT_EQ(a[2], 0.0f);  // non-finite -> 0
  EXPECT_FLOAT_EQ(a[3], 0.6f);  // (3, 0, 4) shortened to unit length
  EXPECT_FLOAT_EQ(a[4], 0.0f);
  EXPECT_FLOAT_EQ(a[5], 0.8f);
  EXPECT_FLOAT_EQ(a[6], 0.25f);  // s: the observed one, not the prediction
  const float short_v[7] = {0.0f, 0.0f, 0.0f, 0.3f, 0.4f, 0.0f, 0.1f};
  trainer::feed_back_action(short_v, 0.1f, a);
  EXPECT_FLOAT_EQ(a[3], 0.3f);  // shorter than 1: kept (a slowing camera)
  EXPECT_FLOAT_EQ(a[4], 0.4f);
}

TEST(ModelsRollout, RolloutFeedsTheNetworkItsOwnPredictions) {
  // A residual net whose MLP 2 adds a constant change (its last bias) and nothing else: a rollout
  // accumulates that change step by step, whatever the clip's own actions are.
  auto net = std::make_unique<fl::ActionNetwork>();
  net->mlp2_b.b[0] = 0.1f;  // w_x grows by 0.1 per step
  trainer::VideoEmbeddings clip;
  clip.steps = 6;
  clip.fg.assign(6 * kFgEmbedding, 0.0f);
  clip.bg.assign(6 * kBgEmbedding, 0.0f);
  clip.action.assign(6 * kActionDim, 0.0f);
  for (int k = 0; k < 6; ++k) clip.action[static_cast<std::size_t>(k) * kActionDim + 6] = 0.1f * static_cast<float>(k + 1);
  std::vector<float> v(kStyleFeature, 0.0f);
  std::vector<std::vector<float>> seen;
  trainer::rollout_actions(*net, v.data(), clip, [&](int k, const float* p) {
    EXPECT_EQ(k, static_cast<int>(seen.size()));
    seen.emplace_back(p, p + kActionDim);
  });
  ASSERT_EQ(seen.size(), 5u);
  for (std::size_t k = 0; k < seen.size(); ++k) {
    EXPECT_NEAR(seen[k][0], 0.1f * static_cast<float>(k + 1), 1e-6) << k;  // fed back: 0.1, 0.2, ...
    EXPECT_NEAR(seen[k][6], 0.1f * static_cast<float>(k + 1), 1e-6) << k;  // s: the clip's s_k carried
  }
  trainer::VideoEmbeddings one = clip;
  one.steps = 1;
  int calls = 0;
  trainer::rollout_actions(*net, v.data(), one, [&](int, const float*) { ++calls; });
  EXPECT_EQ(calls, 0);  // no successor, no step
}

}  // namespace
