#include "models/trainer/calibrate.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "models/nets/quant_blob.hpp"
#include "models/trainer/embed.hpp"

namespace imitfilm::models::trainer {

namespace {

// Runs one LSTM over a sequence and records max |c| over every step; hs receives every h_t.
template <std::size_t In, std::size_t H>
void lstm_track(const fl::LstmWeights<In, H>& w, const float* xs, std::size_t steps, float* hs, float& cell_max) {
  std::array<float, H> h{}, c{};
  std::array<float, 4 * H> gates{};
  for (std::size_t t = 0; t < steps; ++t) {
    fl::lstm_cell(w.view(), xs + t * In, h.data(), c.data(), gates.data());
    for (std::size_t u = 0; u < H; ++u) cell_max = std::max(cell_max, std::fabs(c[u]));
    if (hs != nullptr) std::copy(h.begin(), h.end(), hs + t * H);
  }
}

// Robust range of a sample: the 0.05 % and 99.95 % quantiles (a few outliers of the KLT field would
// otherwise coarsen the step for every value).
void robust_range(std::vector<float>& v, float& lo, float& hi) {
  if (v.empty()) {
    lo = hi = 0.0f;
    return;
  }
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  lo = v[static_cast<std::size_t>(0.0005 * static_cast<double>(n - 1))];
  hi = v[static_cast<std::size_t>(0.9995 * static_cast<double>(n - 1))];
}

}  // namespace

nets::CalibrationRanges calibrate(const nets::FloatModels& m, const std::vector<features::ClipFeatures>& clips,
                                  int max_videos, int* snippets_used, int* videos_used) {
  nets::CalibrationRanges r;
  r.att_fg_min = r.att_bg_min = r.ctx_min = r.act_min = INFINITY;
  r.att_fg_max = r.att_bg_max = r.ctx_max = r.act_max = -INFINITY;
  std::vector<const features::ClipFeatures*> pick;
  const std::size_t n = clips.size();
  const std::size_t want = std::min<std::size_t>(n, static_cast<std::size_t>(std::max(1, max_videos)));
  for (std::size_t k = 0; k < want; ++k) pick.push_back(&clips[k * n / want]);  // spread over the styles
  std::vector<float> fgv, bgv;
  int snippets = 0, videos = 0;
  auto ws = std::make_unique<fl::StyleWorkspace>();
  for (const features::ClipFeatures* base : pick) {
    for (int flip = 0; flip < 2; ++flip) {
      const features::ClipFeatures c = flip ? features::flip_horizontal(*base) : *base;
      const int t = c.snippets();
      if (t < 1) continue;
      ++videos;
      fgv.insert(fgv.end(), c.fg.begin(), c.fg.end());
      bgv.insert(bgv.end(), c.bg.begin(), c.bg.end());
      VideoEmbeddings e;
      e.steps = t;
      e.fg.resize(static_cast<std::size_t>(t) * kFgEmbedding);
      e.bg.resize(static_cast<std::size_t>(t) * kBgEmbedding);
      std::vector<float> hs(kSnippetLen * kBgEmbedding);
      for (int k = 0; k < t; ++k) {
        lstm_track(m.fg_enc, c.fg_snippet(k), kSnippetLen, hs.data(), r.cell_fg_enc);
        std::copy_n(hs.data() + (kSnippetLen - 1) * kFgEmbedding, kFgEmbedding, e.fg.data() + static_cast<std::size_t>(k) * kFgEmbedding);
        lstm_track(m.bg_enc, c.bg_snippet(k), kSnippetLen, hs.data(), r.cell_bg_enc);
        std::copy_n(hs.data() + (kSnippetLen - 1) * kBgEmbedding, kBgEmbedding, e.bg.data() + static_cast<std::size_t>(k) * kBgEmbedding);
      }
      snippets += t;
      const std::size_t ts = static_cast<std::size_t>(t);
      std::vector<float> cf(ts * kStyleFgHidden), cb(ts * kStyleBgHidden);
      lstm_track(m.style.fg, e.fg.data(), ts, cf.data(), r.cell_style_fg);
      lstm_track(m.style.bg, e.bg.data(), ts, cb.data(), r.cell_style_bg);
      for (std::size_t k = 0; k < ts; ++k) {
        float sf = m.style.fg_attention.b, sb = m.style.bg_attention.b;
        for (std::size_t u = 0; u < kStyleFgHidden; ++u) sf += m.style.fg_attention.w[u] * cf[k * kStyleFgHidden + u];
        for (std::size_t u = 0; u < kStyleBgHidden; ++u) sb += m.style.bg_attention.w[u] * cb[k * kStyleBgHidden + u];
        r.att_fg_min = std::min(r.att_fg_min, sf);
        r.att_fg_max = std::max(r.att_fg_max, sf);
        r.att_bg_min = std::min(r.att_bg_min, sb);
        r.att_bg_max = std::max(r.att_bg_max, sb);
      }
      std::array<float, kStyleFeature> v{};
      std::array<float, kStyleClasses> p{};
      fl::style_forward(m.style, e.fg.data(), e.bg.data(), ts, *ws, v.data(), p.data());
      std::array<float, kStyleClasses> logits{};
      m.style.classifier.forward(v.data(), logits.data());
      for (float l : logits) r.logit_max_abs = std::max(r.logit_max_abs, std::fabs(l));
      // Action network with the clip as its own demo; both action nets' ranges would be the same
      // shapes, the shipped one is m.action.
      for (std::size_t k = 0; k < ts; ++k) {
        std::array<float, kContextIn> in{};
        std::copy(v.begin(), v.end(), in.begin());
        std::copy_n(e.fg.data() + k * kFgEmbedding, kFgEmbedding, in.begin() + kStyleFeature);
        std::copy_n(e.bg.data() + k * kBgEmbedding, kBgEmbedding, in.begin() + kStyleFeature + kFgEmbedding);
        std::array<float, kContextHidden> h1{};
        m.action.mlp1_a.forward(in.data(), h1.data());
        fl::relu(h1.data(), h1.size());
        for (float x : h1) r.m1a_max = std::max(r.m1a_max, x);
        std::array<float, kActionIn> in2{};
        m.action.mlp1_b.forward(h1.data(), in2.data());
        const float* a = c.snippet_action(static_cast<int>(k));
        for (std::size_t d = 0; d < kContextDim; ++d) {
          r.ctx_min = std::min(r.ctx_min, in2[d]);
          r.ctx_max = std::max(r.ctx_max, in2[d]);
        }
        for (std::size_t d = 0; d < kActionDim; ++d) {
          in2[kContextDim + d] = a[d];
          r.act_min = std::min(r.act_min, a[d]);
          r.act_max = std::max(r.act_max, a[d]);
        }
        std::array<float, kActionHidden> h2{};
        m.action.mlp2_a.forward(in2.data(), h2.data());
        fl::relu(h2.data(), h2.size());
        for (float x : h2) r.m2a_max = std::max(r.m2a_max, x);
        std::array<float, kActionDim> o{};
        m.action.mlp2_b.forward(h2.data(), o.data());
        // MLP 2's output is the change of the action (the residual): its own range sets the scale.
        for (float x : o) r.out_max_abs = std::max(r.out_max_abs, std::fabs(x));
      }
    }
  }
  robust_range(fgv, r.fg_min, r.fg_max);
  robust_range(bgv, r.bg_min, r.bg_max);
  if (snippets_used != nullptr) *snippets_used = snippets;
  if (videos_used != nullptr) *videos_used = videos;
  return r;
}

bool quantize(const nets::FloatModels& m, const std::vector<features::ClipFeatures>& train, nets::QuantModels& q,
              QuantizeSummary& summary, std::string& error) {
  summary.ranges = calibrate(m, train, kCalibrationVideos, &summary.calibration_snippets, &summary.calibration_videos);
  const nets::QuantizeResult res = nets::quantize_models(m, summary.ranges, q);
  if (res.status != quant::Status::kOk) {
    error = std::string(res.layer) + ": " + quant::to_string(res.status);
    return false;
  }
  return true;
}

bool quantize_and_write(const nets::FloatModels& m, const std::vector<features::ClipFeatures>& train,
                        std::uint64_t data_digest, std::uint64_t seed, std::vector<std::uint8_t>& out, std::size_t& size,
                        QuantizeSummary& summary, std::string& error) {
  auto q = std::make_unique<nets::QuantModels>();
  if (!quantize(m, train, *q, summary, error)) return false;
  out.assign(nets::quant_blob_capacity(), 0);
  const blob::BlobStatus st = nets::write_quant_blob(*q, data_digest, seed, out.data(), out.size(), size);
  if (st != blob::BlobStatus::kOk) {
    error = blob::to_string(st);
    return false;
  }
  return true;
}

}  // namespace imitfilm::models::trainer
