// MF-010..MF-013: the whole float networks have the shapes of DESIGN.md section 5 and behave as their
// definitions say (softmax sums to one, attention weights are a distribution, ReLU hidden layers).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "models/float/networks.hpp"

namespace fl = imitfilm::models::fl;
namespace m = imitfilm::models;

namespace {
template <typename A>
void fill(A& a, std::mt19937& rng, float scale) {
  std::uniform_real_distribution<float> u(-scale, scale);
  for (float& v : a) v = u(rng);
}
}  // namespace

TEST(FloatNetworks, StyleNetworkShapesAndDistributions) {
  std::mt19937 rng(70);
  auto net = std::make_unique<fl::StyleNetwork>();
  fill(net->fg.w_ih, rng, 0.17f);
  fill(net->fg.w_hh, rng, 0.17f);
  fill(net->bg.w_ih, rng, 0.12f);
  fill(net->bg.w_hh, rng, 0.12f);
  fill(net->fg_attention.w, rng, 0.5f);
  fill(net->bg_attention.w, rng, 0.5f);
  fill(net->classifier.w, rng, 0.3f);
  constexpr std::size_t kT = 9;
  std::vector<float> fg(kT * m::kFgEmbedding), bg(kT * m::kBgEmbedding);
  for (float& v : fg) v = std::uniform_real_distribution<float>(-1, 1)(rng);
  for (float& v : bg) v = std::uniform_real_distribution<float>(-1, 1)(rng);
  auto ws = std::make_unique<fl::StyleWorkspace>();
  float v[m::kStyleFeature];
  float probs[m::kStyleClasses];
  ASSERT_EQ(fl::style_forward(*net, fg.data(), bg.data(), kT, *ws, v, probs), fl::NetStatus::kOk);
  float sum = 0, bsum_fg = 0, bsum_bg = 0;
  for (float p : probs) {
    EXPECT_GT(p, 0.0f);
    sum += p;
  }
  for (std::size_t t = 0; t < kT; ++t) {
    bsum_fg += ws->beta_fg[t];
    bsum_bg += ws->beta_bg[t];
  }
  EXPECT_NEAR(sum, 1.0f, 1e-5f);
  EXPECT_NEAR(bsum_fg, 1.0f, 1e-5f);
  EXPECT_NEAR(bsum_bg, 1.0f, 1e-5f);
  // v is a convex combination of hidden states: inside [-1, 1].
  for (float x : v) EXPECT_LE(std::fabs(x), 1.0f);
  EXPECT_EQ(fl::style_forward(*net, fg.data(), bg.data(), 0, *ws, v, probs), fl::NetStatus::kZeroSteps);
  EXPECT_EQ(fl::style_forward(*net, fg.data(), bg.data(), m::kMaxStyleSteps + 1, *ws, v, probs),
            fl::NetStatus::kTooManySteps);
}

TEST(FloatNetworks, ActionNetworkIsPiecewiseLinear) {
  std::mt19937 rng(71);
  auto net = std::make_unique<fl::ActionNetwork>();
  fill(net->mlp1_a.w, rng, 0.07f);
  fill(net->mlp1_b.w, rng, 0.09f);
  fill(net->mlp2_a.w, rng, 0.12f);
  fill(net->mlp2_b.w, rng, 0.12f);
  float v[96], fg[32], bg[64], ctx[64], a[7], next[7], next2[7];
  for (float* p : {v, fg, bg}) {
    for (int k = 0; k < 32; ++k) p[k] = std::uniform_real_distribution<float>(-1, 1)(rng);
  }
  for (int k = 32; k < 96; ++k) v[k] = 0.5f;
  for (int k = 32; k < 64; ++k) bg[k] = -0.5f;
  for (float& x : a) x = 0.2f;
  fl::action_context(*net, v, fg, bg, ctx);
  fl::action_next(*net, ctx, a, next);
  // With zero biases, both MLPs are positively homogeneous: scaling every input by 2 doubles the output.
  float v2[96], fg2[32], bg2[64], ctx2[64], a2[7];
  for (int k = 0; k < 96; ++k) v2[k] = 2 * v[k];
  for (int k = 0; k < 32; ++k) fg2[k] = 2 * fg[k];
  for (int k = 0; k < 64; ++k) bg2[k] = 2 * bg[k];
  for (int k = 0; k < 7; ++k) a2[k] = 2 * a[k];
  fl::action_context(*net, v2, fg2, bg2, ctx2);
  for (int k = 0; k < 64; ++k) EXPECT_NEAR(ctx2[k], 2 * ctx[k], 1e-5f);
  fl::action_next(*net, ctx2, a2, next2);
  for (int k = 0; k < 7; ++k) EXPECT_NEAR(next2[k], 2 * next[k], 1e-5f);
}

TEST(FloatNetworks, ActionNetworkIsResidual) {  // MF-012: next = current + MLP 2's output
  std::mt19937 rng(72);
  auto net = std::make_unique<fl::ActionNetwork>();
  fill(net->mlp2_a.w, rng, 0.12f);
  float ctx[64], a[7], next[7];
  for (float& x : ctx) x = std::uniform_real_distribution<float>(-1, 1)(rng);
  for (int k = 0; k < 7; ++k) a[k] = 0.1f * static_cast<float>(k) - 0.3f;
  // MLP 2's last layer all zero: the network holds the current action exactly.
  fl::action_next(*net, ctx, a, next);
  for (int k = 0; k < 7; ++k) EXPECT_EQ(next[k], a[k]) << k;
  // Its bias alone: the action moves by exactly that bias.
  for (int k = 0; k < 7; ++k) net->mlp2_b.b[static_cast<std::size_t>(k)] = 0.25f * static_cast<float>(k + 1);
  fl::action_next(*net, ctx, a, next);
  for (int k = 0; k < 7; ++k) EXPECT_FLOAT_EQ(next[k], a[k] + 0.25f * static_cast<float>(k + 1)) << k;
}
