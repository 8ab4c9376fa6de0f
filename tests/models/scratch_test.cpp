// TRN-030..TRN-033: the scratch baseline's trainer (models/trainer/scratch.hpp) on a tiny synthetic
// segment: deterministic (same seed and threads -> the same blob bytes), it lowers its training loss,
// its blob is a quantised action network the integer runtime accepts, and a segment too short to
// hold one action step is refused.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "models/nets/int_networks.hpp"
#include "models/nets/quant_blob.hpp"
#include "models/trainer/scratch.hpp"

namespace {

using namespace imitfilm;
using namespace imitfilm::models;

// 40 frames (9 snippets): smooth features and a camera action that turns and slows down, so that
// a_{t+1} depends on the observation and a_t.
features::ClipFeatures tiny_demo() {
  features::ClipFeatures c;
  c.name = "tiny";
  c.style = 3;
  c.frames = 40;
  std::mt19937 rng(5);
  std::normal_distribution<float> n(0.0f, 0.05f);
  for (int f = 0; f < c.frames; ++f) {
    const float t = static_cast<float>(f) / 4.0f;
    const float fg[6] = {0.5f + 0.1f * std::sin(t), 0.5f, 0.1f, 0.3f + 0.01f * t, std::sin(0.3f * t), std::cos(0.3f * t)};
    c.fg.insert(c.fg.end(), fg, fg + 6);
    for (int k = 0; k < 128; ++k) c.bg.push_back(0.5f * std::sin(0.2f * t + 0.1f * static_cast<float>(k)) + n(rng));
    const float a[7] = {0.0f, 0.0f, 0.4f * std::cos(0.2f * t), 0.8f - 0.02f * t, 0.6f, 0.0f, 0.3f + 0.01f * t};
    c.action.insert(c.action.end(), a, a + 7);
  }
  return c;
}

const nets::FloatModels& shipped(std::uint64_t& digest) {
  static std::uint64_t d = 0;
  static std::unique_ptr<nets::FloatModels> m = [] {
    std::string error;
    auto p = trainer::load_shipped_float_models(d, error);
    EXPECT_NE(p, nullptr) << error;
    return p;
  }();
  digest = d;
  return *m;
}

TEST(ModelsScratch, DeterministicAndLowersItsLoss) {  // TRN-030, TRN-031
  std::uint64_t digest = 0;
  const nets::FloatModels& m = shipped(digest);
  const features::ClipFeatures demo = tiny_demo();
  ASSERT_EQ(demo.snippets(), 9);
  trainer::ScratchConfig cfg;
  cfg.seed = 7;
  cfg.threads = 2;
  cfg.steps = 200;
  const trainer::ScratchResult a = trainer::train_scratch_segment(m, digest, demo, 1, 9, cfg);
  ASSERT_TRUE(a.ok) << a.error;
  const trainer::ScratchResult b = trainer::train_scratch_segment(m, digest, demo, 1, 9, cfg);
  ASSERT_TRUE(b.ok) << b.error;
  EXPECT_EQ(a.tuples, 7);  // snippets 1..8, each with a successor
  EXPECT_EQ(a.blob, b.blob) << "same seed and threads must give the same bytes";
  EXPECT_EQ(a.final_loss, b.final_loss);
  cfg.seed = 8;
  const trainer::ScratchResult c = trainer::train_scratch_segment(m, digest, demo, 1, 9, cfg);
  ASSERT_TRUE(c.ok) << c.error;
  EXPECT_NE(a.blob, c.blob) << "the seed decides the random initial weights";
  EXPECT_LT(a.final_loss, 0.5 * a.initial_loss) << "initial " << a.initial_loss << ", final " << a.final_loss;
  std::printf("[TRN-031] loss %.4f -> %.4f over %d tuples, %d steps; train %.3f s, quantise %.3f s; blob %zu bytes\n",
              a.initial_loss, a.final_loss, a.tuples, cfg.steps, a.train_s, a.quantize_s, a.blob.size());
}

TEST(ModelsScratch, BlobIsAnActionNetworkOfTheShippedModels) {  // TRN-032
  std::uint64_t digest = 0;
  const nets::FloatModels& m = shipped(digest);
  trainer::ScratchConfig cfg;
  cfg.steps = 50;
  const trainer::ScratchResult r = trainer::train_scratch_segment(m, digest, tiny_demo(), 0, 9, cfg);
  ASSERT_TRUE(r.ok) << r.error;
  auto q = std::make_unique<nets::QuantModels>();
  blob::BlobHeader h;
  ASSERT_EQ(nets::read_quant_action_blob(r.blob.data(), r.blob.size(), *q, &h), blob::BlobStatus::kOk);
  EXPECT_EQ(h.data_digest, digest);
  EXPECT_EQ(h.seed, cfg.seed);
  // Only the action network: not a full quantised model blob.
  auto full = std::make_unique<nets::QuantModels>();
  EXPECT_EQ(nets::read_quant_blob(r.blob.data(), r.blob.size(), *full, nullptr), blob::BlobStatus::kMissingTensor);
  auto net = std::make_unique<nets::IntActionNet>();
  ASSERT_EQ(net->configure(*q), nets::IntStatus::kOk) << net->failed_layer();
  // The int8 network follows its float weights on the training tuples (calibrated on them).
  const features::ClipFeatures seg = trainer::segment_clip(tiny_demo(), 0, 9);
  const trainer::ScratchTuples t = trainer::scratch_tuples(m, seg);
  ASSERT_EQ(t.n, 8);
  double worst = 0.0;
  for (int k = 0; k < t.n; ++k) {
    std::int8_t v[kStyleFeature], fe[kFgEmbedding], be[kBgEmbedding];
    const auto q8 = [](float x) {
      const float y = std::round(x * 128.0f);
      return static_cast<std::int8_t>(y < -128 ? -128 : (y > 127 ? 127 : y));
    };
    for (std::size_t i = 0; i < kStyleFeature; ++i) v[i] = q8(t.v[i]);
    for (std::size_t i = 0; i < kFgEmbedding; ++i) fe[i] = q8(t.fg[static_cast<std::size_t>(k) * kFgEmbedding + i]);
    for (std::size_t i = 0; i < kBgEmbedding; ++i) be[i] = q8(t.bg[static_cast<std::size_t>(k) * kBgEmbedding + i]);
    float next_i[kActionDim], ctx[kContextDim], next_f[kActionDim];
    ASSERT_EQ(net->action(v, fe, be, t.a.data() + k * 7, next_i), nets::IntStatus::kOk);
    fl::action_context(*r.net, t.v.data(), t.fg.data() + k * 32, t.bg.data() + k * 64, ctx);
    fl::action_next(*r.net, ctx, t.a.data() + k * 7, next_f);
    for (std::size_t d = 0; d < kActionDim; ++d) worst = std::max(worst, static_cast<double>(std::fabs(next_i[d] - next_f[d])));
  }
  EXPECT_LT(worst, 0.1);
}

TEST(ModelsScratch, SegmentWithoutAnActionStepIsRefused) {  // TRN-033
  std::uint64_t digest = 0;
  const nets::FloatModels& m = shipped(digest);
  const trainer::ScratchResult r = trainer::train_scratch_segment(m, digest, tiny_demo(), 4, 5, trainer::ScratchConfig{});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("fewer than 2 snippets"), std::string::npos) << r.error;
  EXPECT_TRUE(r.blob.empty());
  const trainer::ScratchResult e = trainer::train_scratch_segment(m, digest, tiny_demo(), 9, 12, trainer::ScratchConfig{});
  EXPECT_FALSE(e.ok);
}

}  // namespace
