// The scratch baseline's data, calibration and quantisation (models/trainer/scratch.hpp). No
// libtorch here: the training loop itself is fit_scratch_action in trainer.cpp.

#include "models/trainer/scratch.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "models/nets/float_blob.hpp"
#include "models/nets/quant_blob.hpp"
#include "models/nets/quantize_models.hpp"
#include "models/trainer/calibrate.hpp"
#include "models/trainer/embed.hpp"

namespace imitfilm::models::trainer {

namespace {
double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

features::ClipFeatures segment_clip(const features::ClipFeatures& demo, int s0, int s1) {
  features::ClipFeatures c;
  c.name = demo.name + "+segment" + std::to_string(s0) + "-" + std::to_string(s1);
  c.style = demo.style;
  c.train = demo.train;
  c.flipped = demo.flipped;
  s1 = std::min(s1, demo.snippets());
  if (s0 < 0 || s1 <= s0) return c;
  const std::size_t f0 = static_cast<std::size_t>(s0) * features::kSnippetStride;
  const std::size_t f1 = static_cast<std::size_t>(s1 - 1) * features::kSnippetStride + kSnippetLen;  // exclusive
  c.frames = static_cast<int>(f1 - f0);
  c.fg.assign(demo.fg.begin() + static_cast<long>(f0 * features::kFgDim), demo.fg.begin() + static_cast<long>(f1 * features::kFgDim));
  c.bg.assign(demo.bg.begin() + static_cast<long>(f0 * features::kBgDim), demo.bg.begin() + static_cast<long>(f1 * features::kBgDim));
  c.action.assign(demo.action.begin() + static_cast<long>(f0 * features::kActDim),
                  demo.action.begin() + static_cast<long>(f1 * features::kActDim));
  return c;
}

ScratchTuples scratch_tuples(const nets::FloatModels& shipped, const features::ClipFeatures& segment) {
  ScratchTuples t;
  const VideoEmbeddings e = embed_video(shipped, segment);
  if (e.steps < 1) return t;
  // v of the segment, as the style file's v (the int8 network's) approximates it.
  t.v.assign(kStyleFeature, 0.0f);
  std::array<float, kStyleClasses> p{};
  auto ws = std::make_unique<fl::StyleWorkspace>();
  fl::style_forward(shipped.style, e.fg.data(), e.bg.data(), static_cast<std::size_t>(e.steps), *ws, t.v.data(), p.data());
  const auto put = [](std::vector<float>& dst, const std::vector<float>& src, int k, std::size_t dim) {
    dst.insert(dst.end(), src.begin() + static_cast<long>(static_cast<std::size_t>(k) * dim),
               src.begin() + static_cast<long>(static_cast<std::size_t>(k + 1) * dim));
  };
  for (int k = 0; k + 1 < e.steps; ++k) {
    put(t.fg, e.fg, k, kFgEmbedding);
    put(t.bg, e.bg, k, kBgEmbedding);
    put(t.a, e.action, k, kActionDim);
    put(t.a1, e.action, k + 1, kActionDim);
    ++t.n;
  }
  return t;
}

ScratchResult train_scratch_segment(const nets::FloatModels& shipped, std::uint64_t models_digest,
                                    const features::ClipFeatures& demo, int s0, int s1, const ScratchConfig& cfg) {
  ScratchResult r;
  const features::ClipFeatures seg = segment_clip(demo, s0, s1);
  const ScratchTuples t = scratch_tuples(shipped, seg);
  r.tuples = t.n;
  if (t.n < 1) {
    r.error = "segment of snippets [" + std::to_string(s0) + ", " + std::to_string(s1) +
              ") has fewer than 2 snippets: nothing to learn an action step from";
    return r;
  }
  auto t0 = std::chrono::steady_clock::now();
  r.net = std::make_unique<fl::ActionNetwork>();
  try {
    r.final_loss = fit_scratch_action(t, cfg, *r.net, r.initial_loss);
  } catch (const std::exception& e) {
    r.error = std::string("scratch training failed: ") + e.what();
    return r;
  }
  r.train_s = since(t0);
  t0 = std::chrono::steady_clock::now();
  // The existing post-training quantiser on the shipped models with this action network, calibrated
  // on the segment alone (and its flip, as calibrate() always does). Only the action network's part
  // is written out: the encoders and style network stay the shipped ones in flight, and their
  // quantisation does not depend on the action network's ranges (models/nets/README.md).
  auto m = std::make_unique<nets::FloatModels>(shipped);
  m->action = *r.net;
  const std::vector<features::ClipFeatures> calib{seg};
  auto q = std::make_unique<nets::QuantModels>();
  QuantizeSummary summary;
  summary.ranges = calibrate(*m, calib, 1, &summary.calibration_snippets, &summary.calibration_videos);
  const nets::QuantizeResult res = nets::quantize_models(*m, summary.ranges, *q);
  if (res.status != quant::Status::kOk) {
    r.error = std::string("scratch quantisation failed at ") + res.layer + ": " + quant::to_string(res.status);
    return r;
  }
  r.blob.assign(nets::quant_action_blob_capacity(), 0);
  std::size_t size = 0;
  const blob::BlobStatus st = nets::write_quant_action_blob(*q, models_digest, cfg.seed, r.blob.data(), r.blob.size(), size);
  if (st != blob::BlobStatus::kOk) {
    r.error = std::string("scratch blob: ") + blob::to_string(st);
    return r;
  }
  r.blob.resize(size);
  r.quantize_s = since(t0);
  r.ok = true;
  return r;
}

std::unique_ptr<nets::FloatModels> load_float_models(const std::string& path, std::uint64_t& digest, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot read the float models '" + path + "'";
    return nullptr;
  }
  const std::vector<std::uint8_t> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto m = std::make_unique<nets::FloatModels>();
  blob::BlobHeader h;
  const blob::BlobStatus st = nets::read_float_blob(b.data(), b.size(), *m, &h);
  if (st != blob::BlobStatus::kOk) {
    error = "the float models '" + path + "' were refused: " + blob::to_string(st);
    return nullptr;
  }
  digest = h.data_digest;
  return m;
}

std::unique_ptr<nets::FloatModels> load_shipped_float_models(std::uint64_t& digest, std::string& error) {
#ifdef IMITFILM_SHIPPED_WEIGHTS_DIR
  return load_float_models(std::string(IMITFILM_SHIPPED_WEIGHTS_DIR) + "/float.imfb", digest, error);
#else
  (void)digest;
  error = "this build does not know where the shipped weights are";
  return nullptr;
#endif
}

}  // namespace imitfilm::models::trainer
