// End to end on a tiny simulated dataset (TRN-001..TRN-012): features, training every model, blobs,
// float reference against libtorch on the trained weights, quantisation and the int8 runtime.
// The shipped weights (models/weights) are checked the same way when they exist.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "models/features/extract.hpp"
#include "models/nets/float_blob.hpp"
#include "models/nets/int_networks.hpp"
#include "models/nets/quant_blob.hpp"
#include "models/trainer/calibrate.hpp"
#include "models/trainer/embed.hpp"
#include "models/trainer/trainer.hpp"
#include "tests/models/tiny_dataset.hpp"

namespace {

using namespace imitfilm;
using namespace imitfilm::models;

const features::DatasetFeatures& tiny() {
  static const features::DatasetFeatures d = [] {
    const std::string dir = modeltest::make_tiny_dataset("imitfilm_trainer_test", 2, 1, 6.0);
    features::DatasetFeatures loaded = features::load_dataset(dir);
    std::filesystem::remove_all(dir);  // about 110 MB of frames; the features stay in memory
    return loaded;
  }();
  return d;
}

std::vector<features::ClipFeatures> split(bool train) {
  std::vector<features::ClipFeatures> out;
  for (const auto& c : tiny().clips)
    if (c.train == train) out.push_back(c);
  return out;
}

std::vector<std::uint8_t> to_blob(nets::FloatModels& m) {
  std::vector<std::uint8_t> b(nets::float_blob_capacity());
  std::size_t n = 0;
  EXPECT_EQ(nets::write_float_blob(m, 1, 1, b.data(), b.size(), n), blob::BlobStatus::kOk);
  b.resize(n);
  return b;
}

// Float versus int8 pipelines on the clips: style top-1 agreement and the action MSE of both.
struct Agreement {
  double top1 = 0, mse_float = 0, mse_int = 0, max_logit_diff = 0;
};
Agreement compare(const nets::FloatModels& f, const nets::QuantModels& q, const std::vector<features::ClipFeatures>& clips) {
  auto n = std::make_unique<nets::IntNetworks>();
  EXPECT_EQ(n->configure(q), nets::IntStatus::kOk) << n->failed_layer();
  auto ws = std::make_unique<fl::StyleWorkspace>();
  Agreement a;
  int agree = 0, total = 0;
  long long ns = 0;
  for (const auto& c : clips) {
    const trainer::VideoEmbeddings e = trainer::embed_video(f, c);
    const std::size_t t = static_cast<std::size_t>(e.steps);
    std::vector<std::int8_t> qf(t * kFgEmbedding), qb(t * kBgEmbedding);
    for (std::size_t k = 0; k < t; ++k) {
      n->encode_fg(c.fg_snippet(static_cast<int>(k)), qf.data() + k * kFgEmbedding);
      n->encode_bg(c.bg_snippet(static_cast<int>(k)), qb.data() + k * kBgEmbedding);
    }
    std::array<float, kStyleFeature> v{};
    std::array<float, kStyleClasses> p{}, lq{};
    std::array<std::int8_t, kStyleFeature> vq{};
    fl::style_forward(f.style, e.fg.data(), e.bg.data(), t, *ws, v.data(), p.data());
    std::array<float, kStyleClasses> lf{};
    f.style.classifier.forward(v.data(), lf.data());
    EXPECT_EQ(n->style(qf.data(), qb.data(), t, vq.data(), lq.data()), nets::IntStatus::kOk);
    for (std::size_t k = 0; k < kStyleClasses; ++k) a.max_logit_diff = std::max(a.max_logit_diff, static_cast<double>(std::fabs(lf[k] - lq[k])));
    const auto am = [](const std::array<float, kStyleClasses>& x) { return std::max_element(x.begin(), x.end()) - x.begin(); };
    agree += am(lf) == am(lq) ? 1 : 0;
    ++total;
    for (std::size_t k = 0; k + 1 < t; ++k) {
      const float* act = e.action.data() + k * kActionDim;
      std::array<float, kContextDim> ctx{};
      std::array<float, kActionDim> pf{}, pq{};
      fl::action_context(f.action, v.data(), e.fg.data() + k * kFgEmbedding, e.bg.data() + k * kBgEmbedding, ctx.data());
      fl::action_next(f.action, ctx.data(), act, pf.data());
      n->action(vq.data(), qf.data() + k * kFgEmbedding, qb.data() + k * kBgEmbedding, act, pq.data());
      for (std::size_t d = 0; d < kActionDim; ++d) {
        a.mse_float += (pf[d] - act[kActionDim + d]) * (pf[d] - act[kActionDim + d]);
        a.mse_int += (pq[d] - act[kActionDim + d]) * (pq[d] - act[kActionDim + d]);
      }
      ++ns;
    }
  }
  a.top1 = total ? static_cast<double>(agree) / total : 0.0;
  if (ns) {
    a.mse_float /= static_cast<double>(ns * 7);
    a.mse_int /= static_cast<double>(ns * 7);
  }
  return a;
}

TEST(ModelsTrainer, TinyEndToEnd) {  // TRN-001..TRN-012
  const auto train = split(true);
  const auto test = split(false);
  ASSERT_EQ(train.size(), 10u);
  ASSERT_EQ(test.size(), 5u);
  trainer::TrainConfig cfg = trainer::tiny_config(5);
  trainer::TrainReport rep;
  int calls = 0;
  auto m = trainer::train_all(train, cfg, rep, [&](const std::string&, int, int, double loss) {
    ++calls;
    EXPECT_TRUE(std::isfinite(loss));
  });
  ASSERT_TRUE(m);
  EXPECT_EQ(rep.stages.size(), 8u);
  EXPECT_EQ(rep.train_videos, 20);
  EXPECT_GT(rep.action_tuples, 0);
  ASSERT_GE(cfg.action_rollout_rounds, 1);
  EXPECT_EQ(calls, 2 * cfg.ae_epochs + 4 * cfg.style_epochs +
                       2 * (cfg.action_epochs + cfg.action_rollout_rounds * cfg.action_rollout_epochs));

  // Same seed, same threads: the same weights, bit for bit (see README: what is reproducible).
  trainer::TrainReport rep2;
  auto m2 = trainer::train_all(train, cfg, rep2);
  const auto b1 = to_blob(*m), b2 = to_blob(*m2);
  EXPECT_EQ(b1, b2) << "training is not bit-reproducible for a fixed seed and thread count";

  // TRN-013: retraining only the action nets on the run's own encoders and style net gives that
  // run's models exactly (the action stage seeds its own generators); without the rollout rounds
  // (TRN-007) the action nets come out different, and nothing else does.
  trainer::TrainReport rep3;
  auto m3 = trainer::retrain_actions(train, *m, cfg, rep3);
  EXPECT_EQ(to_blob(*m3), b1) << "retrain_actions does not reproduce the full run's action networks";
  EXPECT_EQ(rep3.stages.size(), 2u);
  EXPECT_EQ(rep3.action_tuples, rep.action_tuples);
  trainer::TrainConfig no_rollout = cfg;
  no_rollout.action_rollout_rounds = 0;
  auto m4 = trainer::retrain_actions(train, *m, no_rollout, rep3);
  EXPECT_NE(m4->action.mlp2_b.w, m->action.mlp2_b.w) << "the rollout rounds changed nothing";
  EXPECT_EQ(m4->style.classifier.w, m->style.classifier.w);
  EXPECT_EQ(m4->fg_enc.w_ih, m->fg_enc.w_ih);

  // Float reference against libtorch on the trained weights.
  const trainer::ParityResult p = trainer::torch_parity(*m, test, 5);
  EXPECT_EQ(p.videos, 5);
  EXPECT_LE(p.max(), 1e-5) << "fg_enc " << p.fg_encoder << " bg_enc " << p.bg_encoder << " style " << p.style_probs
                           << " v " << p.style_feature << " action " << p.action << " baselines " << p.baselines;
  std::printf("parity libtorch vs float reference: max %.3g\n", p.max());

  // Quantise with the training clips as calibration set; the int8 runtime follows the float nets.
  auto q = std::make_unique<nets::QuantModels>();
  trainer::QuantizeSummary qs;
  std::string err;
  ASSERT_TRUE(trainer::quantize(*m, train, *q, qs, err)) << err;
  EXPECT_GT(qs.calibration_snippets, 0);
  const Agreement a = compare(*m, *q, test);
  std::printf("tiny int8 vs float: top-1 %.2f, max logit diff %.4f, action MSE %.5f -> %.5f\n", a.top1, a.max_logit_diff,
              a.mse_float, a.mse_int);
  EXPECT_LE(a.max_logit_diff, 0.1);
  EXPECT_LE(a.mse_int, a.mse_float * 1.10 + 1e-4);
}

std::vector<std::uint8_t> read_all(const std::string& path) {
  std::vector<std::uint8_t> b;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return b;
  unsigned char buf[65536];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) b.insert(b.end(), buf, buf + n);
  std::fclose(f);
  return b;
}

TEST(ModelsTrainer, ShippedWeightsMatchLibtorchAndQuantised) {  // TRN-012, NETS-022 on the shipped models
  const std::string dir = IMITFILM_SHIPPED_WEIGHTS_DIR;
  const auto fb = read_all(dir + "/float.imfb");
  const auto qb = read_all(dir + "/quant.imfb");
  if (fb.empty() || qb.empty()) GTEST_SKIP() << "no shipped weights in " << dir;
  auto f = std::make_unique<nets::FloatModels>();
  auto q = std::make_unique<nets::QuantModels>();
  ASSERT_EQ(nets::read_float_blob(fb.data(), fb.size(), *f), blob::BlobStatus::kOk);
  ASSERT_EQ(nets::read_quant_blob(qb.data(), qb.size(), *q), blob::BlobStatus::kOk);
  const auto clips = tiny().clips;
  const trainer::ParityResult p = trainer::torch_parity(*f, clips, 15);
  EXPECT_LE(p.max(), 1e-5) << "fg_enc " << p.fg_encoder << " bg_enc " << p.bg_encoder << " style " << p.style_probs
                           << " v " << p.style_feature << " action " << p.action << " baselines " << p.baselines;
  const Agreement a = compare(*f, *q, clips);
  std::printf("shipped: parity max %.3g; int8 vs float top-1 %.3f, action MSE %.5f -> %.5f\n", p.max(), a.top1, a.mse_float,
              a.mse_int);
  EXPECT_GE(a.top1, 0.99);
  EXPECT_LE(a.mse_int, a.mse_float * 1.10);
}

}  // namespace
