// models/nets integer runtime (NETS-020..NETS-024, NETS-030) on synthetic weights: every kernel path
// gives the same bits, bad parameters are refused, and the int8 networks follow the float reference.
// NETS-011 / NETS-025: the action network alone (IntActionNet) from an action blob. NETS-031: the
// digest that names the encoders and style network a style file comes from.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <type_traits>
#include <vector>

#include "models/nets/float_models.hpp"
#include "models/nets/int_networks.hpp"
#include "models/nets/quant_blob.hpp"
#include "models/nets/quantize_models.hpp"

namespace {

using namespace imitfilm;
using namespace imitfilm::models;

struct Fixture {
  std::unique_ptr<nets::FloatModels> f = std::make_unique<nets::FloatModels>();
  std::unique_ptr<nets::QuantModels> q = std::make_unique<nets::QuantModels>();
  std::vector<float> fg, bg;  // 8 frames each
  Fixture() {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-0.3f, 0.3f);
    nets::for_each_tensor(*f, [&](const char*, float* d, std::uint32_t d0, std::uint32_t d1) {
      for (std::size_t i = 0; i < static_cast<std::size_t>(d0) * d1; ++i) d[i] = u(rng);
    });
    fg.resize(kSnippetLen * kFgFeature);
    bg.resize(kSnippetLen * kBgFeature);
    for (float& x : fg) x = 0.5f + u(rng);
    for (float& x : bg) x = u(rng);
    nets::CalibrationRanges r;
    r.fg_min = 0.0f;
    r.fg_max = 1.0f;
    r.bg_min = -0.4f;
    r.bg_max = 0.4f;
    r.cell_fg_enc = r.cell_bg_enc = r.cell_style_fg = r.cell_style_bg = 2.0f;
    r.att_fg_min = r.att_bg_min = -2.0f;
    r.att_fg_max = r.att_bg_max = 2.0f;
    r.logit_max_abs = 4.0f;
    r.m1a_max = 4.0f;
    r.ctx_min = -3.0f;
    r.ctx_max = 3.0f;
    r.act_min = -1.0f;
    r.act_max = 1.0f;
    r.m2a_max = 4.0f;
    r.out_max_abs = 3.0f;
    const nets::QuantizeResult res = nets::quantize_models(*f, r, *q);
    EXPECT_EQ(res.status, quant::Status::kOk) << res.layer;
  }
};

TEST(ModelsIntNets, AllPathsBitIdentical) {  // NETS-021
  Fixture fx;
  qnn::Path paths[qnn::kPathCount];
  const std::size_t np = qnn::available_paths(paths, qnn::kPathCount);
  auto ref = std::make_unique<nets::IntNetworks>();
  ASSERT_EQ(ref->configure(*fx.q, qnn::Path::kScalar), nets::IntStatus::kOk);
  std::array<std::int8_t, 10 * kFgEmbedding> fe_ref{};
  std::array<std::int8_t, 10 * kBgEmbedding> be_ref{};
  for (int k = 0; k < 10; ++k) {
    ASSERT_EQ(ref->encode_fg(fx.fg.data(), fe_ref.data() + k * kFgEmbedding), nets::IntStatus::kOk);
    ASSERT_EQ(ref->encode_bg(fx.bg.data(), be_ref.data() + k * kBgEmbedding), nets::IntStatus::kOk);
    fx.fg[static_cast<std::size_t>(k)] += 0.05f;  // vary the snippets
    fx.bg[static_cast<std::size_t>(3 * k)] -= 0.05f;
  }
  std::array<std::int8_t, kStyleFeature> v_ref{};
  std::array<float, kStyleClasses> l_ref{};
  ASSERT_EQ(ref->style(fe_ref.data(), be_ref.data(), 10, v_ref.data(), l_ref.data()), nets::IntStatus::kOk);
  const float a[kActionDim] = {0.1f, -0.2f, 0.05f, 0.7f, 0.7f, 0.0f, 0.3f};
  std::array<float, kActionDim> n_ref{};
  ASSERT_EQ(ref->action(v_ref.data(), fe_ref.data(), be_ref.data(), a, n_ref.data()), nets::IntStatus::kOk);
  for (std::size_t p = 0; p < np; ++p) {
    if (paths[p] == qnn::Path::kCuda) continue;
    auto n = std::make_unique<nets::IntNetworks>();
    ASSERT_EQ(n->configure(*fx.q, paths[p]), nets::IntStatus::kOk) << qnn::path_name(paths[p]);
    std::array<std::int8_t, kStyleFeature> v{};
    std::array<float, kStyleClasses> l{};
    std::array<float, kActionDim> nx{};
    std::array<std::int8_t, kFgEmbedding> fe{};
    Fixture fx2;  // same seed: the same inputs as the first snippet above
    ASSERT_EQ(n->encode_fg(fx2.fg.data(), fe.data()), nets::IntStatus::kOk);
    EXPECT_EQ(0, std::memcmp(fe.data(), fe_ref.data(), kFgEmbedding)) << qnn::path_name(paths[p]);
    ASSERT_EQ(n->style(fe_ref.data(), be_ref.data(), 10, v.data(), l.data()), nets::IntStatus::kOk);
    ASSERT_EQ(n->action(v.data(), fe_ref.data(), be_ref.data(), a, nx.data()), nets::IntStatus::kOk);
    EXPECT_EQ(v, v_ref) << qnn::path_name(paths[p]);
    EXPECT_EQ(l, l_ref) << qnn::path_name(paths[p]);
    EXPECT_EQ(nx, n_ref) << qnn::path_name(paths[p]);
  }
}

TEST(ModelsIntNets, FollowsTheFloatReference) {  // NETS-022 (synthetic weights; trained ones: models_trainer_tests)
  Fixture fx;
  auto n = std::make_unique<nets::IntNetworks>();
  ASSERT_EQ(n->configure(*fx.q), nets::IntStatus::kOk);
  std::array<std::int8_t, kFgEmbedding> fe{};
  std::array<float, kFgEmbedding> ff{};
  ASSERT_EQ(n->encode_fg(fx.fg.data(), fe.data()), nets::IntStatus::kOk);
  fl::encode_snippet(fx.f->fg_enc, fx.fg.data(), ff.data());
  for (std::size_t u = 0; u < kFgEmbedding; ++u) EXPECT_NEAR(fe[u] * n->hidden_scale(), ff[u], 0.03) << u;
  std::array<std::int8_t, kBgEmbedding> be{};
  std::array<float, kBgEmbedding> bf{};
  ASSERT_EQ(n->encode_bg(fx.bg.data(), be.data()), nets::IntStatus::kOk);
  fl::encode_snippet(fx.f->bg_enc, fx.bg.data(), bf.data());
  for (std::size_t u = 0; u < kBgEmbedding; ++u) EXPECT_NEAR(be[u] * n->hidden_scale(), bf[u], 0.03) << u;
}

TEST(ModelsIntNets, BadParametersAndInputsRefused) {  // NETS-023
  Fixture fx;
  auto n = std::make_unique<nets::IntNetworks>();
  std::array<std::int8_t, kFgEmbedding> fe{};
  EXPECT_EQ(n->encode_fg(fx.fg.data(), fe.data()), nets::IntStatus::kNotConfigured);
  fx.q->bg_enc.meta[nets::kLstmCellShift] = 20;
  EXPECT_EQ(n->configure(*fx.q), nets::IntStatus::kLayerRefused);
  EXPECT_STREQ(n->failed_layer(), "bg_enc");
  EXPECT_EQ(n->layer_status(), qnn::Status::kCellShiftOutOfRange);
  fx.q->bg_enc.meta[nets::kLstmCellShift] = 11;
  fx.q->m1a.w[5] = -128;
  EXPECT_EQ(n->configure(*fx.q), nets::IntStatus::kLayerRefused);
  EXPECT_STREQ(n->failed_layer(), "m1a");
  fx.q->m1a.w[5] = 1;
  fx.q->io[nets::kIoActionScale] = 0.0f;
  EXPECT_EQ(n->configure(*fx.q), nets::IntStatus::kLayerRefused);
  fx.q->io[nets::kIoActionScale] = 1e-4f;
  ASSERT_EQ(n->configure(*fx.q), nets::IntStatus::kOk);
  fx.fg[3] = NAN;
  EXPECT_EQ(n->encode_fg(fx.fg.data(), fe.data()), nets::IntStatus::kBadInput);
  std::array<std::int8_t, kStyleFeature> v{};
  std::array<float, kStyleClasses> l{};
  EXPECT_EQ(n->style(fe.data(), fe.data(), 0, v.data(), l.data()), nets::IntStatus::kZeroSteps);
  EXPECT_EQ(n->style(fe.data(), fe.data(), kMaxStyleSteps + 1, v.data(), l.data()), nets::IntStatus::kTooManySteps);
}

TEST(ModelsIntNets, StyleModelsDigestNamesTheEncodersAndStyleNetworkOnly) {  // NETS-031
  Fixture fx;
  nets::QuantModels& q = *fx.q;
  const std::uint64_t d = nets::style_models_digest(q, 77);
  EXPECT_EQ(d, nets::style_models_digest(q, 77));
  EXPECT_NE(d, 77u);
  EXPECT_NE(d, nets::style_models_digest(q, 78)) << "the training data's digest counts";
  // The action network does not count: a set whose action network alone was retrained keeps it.
  q.m1a.w[5] = static_cast<std::int8_t>(q.m1a.w[5] ^ 1);
  q.m2b.bias[0] += 3;
  q.io[nets::kIoActionScale] *= 2.0f;
  EXPECT_EQ(nets::style_models_digest(q, 77), d);
  // Every part of the encoders, the style network and its classifier does.
  const auto changes = [&](auto& value, const char* what) {
    const auto kept = value;
    value = static_cast<std::remove_reference_t<decltype(value)>>(value + 1);
    EXPECT_NE(nets::style_models_digest(q, 77), d) << what;
    value = kept;
    EXPECT_EQ(nets::style_models_digest(q, 77), d) << what;
  };
  changes(q.fg_enc.wx[0], "fg_enc.wx");
  changes(q.bg_enc.bias[1], "bg_enc.bias");
  changes(q.style_fg.wh[2], "style_fg.wh");
  changes(q.style_bg.mx[3], "style_bg.mx");
  changes(q.att_fg.w[0], "att_fg.w");
  changes(q.att_bg.meta[0], "att_bg.meta");
  changes(q.cls.bias[4], "cls.bias");
  changes(q.cls.w[7], "cls.w");
}

TEST(ModelsIntNets, ActionNetAloneFromAnActionBlobGivesTheSameBits) {  // NETS-011, NETS-025
  Fixture fx;
  auto whole = std::make_unique<nets::IntNetworks>();
  ASSERT_EQ(whole->configure(*fx.q), nets::IntStatus::kOk);
  // The action tensors alone round-trip; a full blob read as an action blob gives the same tensors.
  std::vector<std::uint8_t> ab(nets::quant_action_blob_capacity()), fb(nets::quant_blob_capacity());
  std::size_t an = 0, fn = 0;
  ASSERT_EQ(nets::write_quant_action_blob(*fx.q, 77, 5, ab.data(), ab.size(), an), blob::BlobStatus::kOk);
  ASSERT_EQ(nets::write_quant_blob(*fx.q, 77, 5, fb.data(), fb.size(), fn), blob::BlobStatus::kOk);
  EXPECT_LT(an, fn / 2);
  auto from_action = std::make_unique<nets::QuantModels>();
  auto from_full = std::make_unique<nets::QuantModels>();
  blob::BlobHeader h;
  ASSERT_EQ(nets::read_quant_action_blob(ab.data(), an, *from_action, &h), blob::BlobStatus::kOk);
  EXPECT_EQ(h.data_digest, 77u);
  ASSERT_EQ(nets::read_quant_action_blob(fb.data(), fn, *from_full, nullptr), blob::BlobStatus::kOk);
  EXPECT_EQ(from_action->m1a.w, fx.q->m1a.w);
  EXPECT_EQ(from_action->m2b.bias, fx.q->m2b.bias);
  EXPECT_EQ(from_action->io, fx.q->io);
  EXPECT_EQ(from_full->m2a.w, fx.q->m2a.w);
  // ... but an action blob is not a whole model blob, and nothing is copied from a refused one.
  auto whole_q = std::make_unique<nets::QuantModels>();
  EXPECT_EQ(nets::read_quant_blob(ab.data(), an, *whole_q, nullptr), blob::BlobStatus::kMissingTensor);
  std::vector<std::uint8_t> bad(ab.begin(), ab.begin() + static_cast<long>(an));
  bad[an / 2] ^= 1;
  auto untouched = std::make_unique<nets::QuantModels>();
  EXPECT_EQ(nets::read_quant_action_blob(bad.data(), an, *untouched, nullptr), blob::BlobStatus::kBadCrc);
  EXPECT_EQ(untouched->m1a.w[0], 0);
  // The action network alone computes the very bits of IntNetworks::action on every path.
  std::array<std::int8_t, kStyleFeature> v{};
  std::array<std::int8_t, kFgEmbedding> fe{};
  std::array<std::int8_t, kBgEmbedding> be{};
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<std::int8_t>(static_cast<int>(i * 13 % 200) - 100);
  ASSERT_EQ(whole->encode_fg(fx.fg.data(), fe.data()), nets::IntStatus::kOk);
  ASSERT_EQ(whole->encode_bg(fx.bg.data(), be.data()), nets::IntStatus::kOk);
  const float a[kActionDim] = {0.1f, -0.2f, 0.05f, 0.7f, 0.7f, 0.0f, 0.3f};
  std::array<float, kActionDim> want{}, got{};
  ASSERT_EQ(whole->action(v.data(), fe.data(), be.data(), a, want.data()), nets::IntStatus::kOk);
  qnn::Path paths[qnn::kPathCount];
  const std::size_t np = qnn::available_paths(paths, qnn::kPathCount);
  for (std::size_t p = 0; p < np; ++p) {
    if (paths[p] == qnn::Path::kCuda) continue;
    auto net = std::make_unique<nets::IntActionNet>();
    EXPECT_EQ(net->action(v.data(), fe.data(), be.data(), a, got.data()), nets::IntStatus::kNotConfigured);
    ASSERT_EQ(net->configure(*from_action, paths[p]), nets::IntStatus::kOk) << net->failed_layer();
    ASSERT_EQ(net->action(v.data(), fe.data(), be.data(), a, got.data()), nets::IntStatus::kOk);
    EXPECT_EQ(got, want) << qnn::path_name(paths[p]);
  }
  // Refused: another hidden-state quantisation than the shipped encoders' (1/128, 0), a bad layer.
  auto net = std::make_unique<nets::IntActionNet>();
  from_action->io[nets::kIoHScale] = 1.0f / 64.0f;
  EXPECT_EQ(net->configure(*from_action), nets::IntStatus::kLayerRefused);
  EXPECT_STREQ(net->failed_layer(), "io");
  from_action->io[nets::kIoHScale] = 1.0f / 128.0f;
  from_action->m2b.w[1] = -128;
  EXPECT_EQ(net->configure(*from_action), nets::IntStatus::kLayerRefused);
  EXPECT_STREQ(net->failed_layer(), "m2b");
  const float nan_a[kActionDim] = {NAN, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(net->action(v.data(), fe.data(), be.data(), nan_a, got.data()), nets::IntStatus::kNotConfigured);
}

}  // namespace
