#include "models/nets/int_networks.hpp"

#include <cmath>

namespace imitfilm::models::nets {

namespace {

template <std::size_t In, std::size_t Out>
qnn::FcParams fc_params(const QFc<In, Out>& q) {
  qnn::FcParams p;
  p.in = In;
  p.out = Out;
  p.weights = q.w.data();
  p.bias = q.bias.data();
  p.multiplier = q.mult.data();
  p.exponent = q.exp.data();
  p.input_zero_point = q.meta[kFcInZp];
  p.output_zero_point = q.meta[kFcOutZp];
  p.output_type = q.meta[kFcOutInt16] != 0 ? qnn::OutputType::kInt16 : qnn::OutputType::kInt8;
  p.relu = q.meta[kFcRelu] != 0;
  return p;
}

template <std::size_t In, std::size_t H>
qnn::LstmParams lstm_params(const QLstm<In, H>& q) {
  qnn::LstmParams p;
  p.in = In;
  p.hidden = H;
  p.input_weights = q.wx.data();
  p.bias = q.bias.data();
  p.input_multiplier = q.mx.data();
  p.input_exponent = q.ex.data();
  p.recurrent_weights = q.wh.data();
  p.recurrent_multiplier = q.mh.data();
  p.recurrent_exponent = q.eh.data();
  p.input_zero_point = q.meta[kLstmInZp];
  p.hidden_zero_point = q.meta[kLstmHZp];
  p.cell_shift = q.meta[kLstmCellShift];
  p.hidden_multiplier = q.meta[kLstmHMult];
  p.hidden_exponent = q.meta[kLstmHExp];
  return p;
}

template <std::size_t H>
qnn::AttentionParams att_params(const QAtt<H>& q) {
  qnn::AttentionParams p;
  p.hidden = H;
  p.score_weights = q.w.data();
  p.score_bias = q.meta[kAttScoreBias];
  p.score_multiplier = q.meta[kAttScoreMult];
  p.score_exponent = q.meta[kAttScoreExp];
  p.input_zero_point = q.meta[kAttInZp];
  p.output_multiplier = q.meta[kAttOutMult];
  p.output_exponent = q.meta[kAttOutExp];
  p.output_zero_point = q.meta[kAttOutZp];
  return p;
}

// round half away from zero, saturated (models/quant's MQ-001 rule)
std::int8_t quantize(float x, float scale, std::int32_t zp) {
  const double q = std::round(static_cast<double>(x) / static_cast<double>(scale)) + zp;
  return static_cast<std::int8_t>(q < -128.0 ? -128.0 : (q > 127.0 ? 127.0 : q));
}

// One layer's configure() result, by name, so a refusal says which layer.
struct LayerStep {
  const char* name;
  qnn::Status st;
};
// False (and the first refused layer's name and status) unless every layer configured.
template <std::size_t N>
bool all_configured(const LayerStep (&steps)[N], const char*& failed_layer, qnn::Status& status) {
  for (const LayerStep& s : steps) {
    if (s.st != qnn::Status::kOk) {
      failed_layer = s.name;
      status = s.st;
      return false;
    }
  }
  return true;
}

}  // namespace

const char* to_string(IntStatus s) {
  switch (s) {
    case IntStatus::kOk: return "ok";
    case IntStatus::kNotConfigured: return "integer networks used before a successful configure()";
    case IntStatus::kLayerRefused: return "a quantised layer was refused by kernels/qnn (see failed_layer())";
    case IntStatus::kZeroSteps: return "the style network needs at least one snippet";
    case IntStatus::kTooManySteps: return "more snippets than kMaxStyleSteps";
    case IntStatus::kBadInput: return "a non-finite input value";
  }
  return "unknown";
}

IntStatus IntNetworks::configure(const QuantModels& q, qnn::Path path) {
  configured_ = false;
  for (std::size_t k = 0; k < kIoCount; ++k) {
    if (!std::isfinite(q.io[k])) {
      failed_layer_ = "io";
      layer_status_ = qnn::Status::kScaleNotPositive;
      return IntStatus::kLayerRefused;
    }
  }
  const float scales[] = {q.io[kIoFgScale], q.io[kIoBgScale], q.io[kIoHScale], q.io[kIoCtxScale], q.io[kIoLogitScale],
                          q.io[kIoActionScale]};
  for (float s : scales) {
    if (!(s > 0.0f)) {
      failed_layer_ = "io";
      layer_status_ = qnn::Status::kScaleNotPositive;
      return IntStatus::kLayerRefused;
    }
  }
  const LayerStep steps[] = {
      {"fg_enc", fg_enc_.configure(lstm_params(q.fg_enc), fg_enc_buf_.memory(), path)},
      {"bg_enc", bg_enc_.configure(lstm_params(q.bg_enc), bg_enc_buf_.memory(), path)},
      {"style_fg", style_fg_.configure(lstm_params(q.style_fg), style_fg_buf_.memory(), path)},
      {"style_bg", style_bg_.configure(lstm_params(q.style_bg), style_bg_buf_.memory(), path)},
      {"att_fg", att_fg_.configure(att_params(q.att_fg), att_fg_buf_.memory(), path)},
      {"att_bg", att_bg_.configure(att_params(q.att_bg), att_bg_buf_.memory(), path)},
      {"cls", cls_.configure(fc_params(q.cls), cls_buf_.memory(), path)},
  };
  if (!all_configured(steps, failed_layer_, layer_status_)) return IntStatus::kLayerRefused;
  // The runtime's chaining assumptions: classifier and action outputs are int16.
  if (cls_.output_type() != qnn::OutputType::kInt16) {
    failed_layer_ = "cls";
    layer_status_ = qnn::Status::kActivationRange;
    return IntStatus::kLayerRefused;
  }
  if (action_.configure(q, path) != IntStatus::kOk) {
    failed_layer_ = action_.failed_layer();
    layer_status_ = action_.layer_status();
    return IntStatus::kLayerRefused;
  }
  io_ = q.io;
  layer_status_ = qnn::Status::kOk;
  failed_layer_ = "";
  configured_ = true;
  return IntStatus::kOk;
}

IntStatus IntNetworks::encode(qnn::Lstm& l, const float* frames, std::size_t dim, float scale, std::int32_t zp,
                              std::int8_t* emb) {
  if (!configured_) return IntStatus::kNotConfigured;
  for (std::size_t i = 0; i < kSnippetLen * dim; ++i) {
    if (!std::isfinite(frames[i])) return IntStatus::kBadInput;
    xq_[i] = quantize(frames[i], scale, zp);
  }
  l.reset();
  l.run_sequence(xq_.data(), kSnippetLen, dim, nullptr);
  const std::int8_t* h = l.hidden_state();
  for (std::size_t u = 0; u < l.hidden(); ++u) emb[u] = h[u];
  return IntStatus::kOk;
}

IntStatus IntNetworks::encode_fg(const float* frames, std::int8_t* embedding) {
  return encode(fg_enc_, frames, kFgFeature, io_[kIoFgScale], static_cast<std::int32_t>(io_[kIoFgZp]), embedding);
}

IntStatus IntNetworks::encode_bg(const float* frames, std::int8_t* embedding) {
  return encode(bg_enc_, frames, kBgFeature, io_[kIoBgScale], static_cast<std::int32_t>(io_[kIoBgZp]), embedding);
}

IntStatus IntNetworks::style(const std::int8_t* fg_emb, const std::int8_t* bg_emb, std::size_t steps, std::int8_t* v,
                             float* logits, std::int32_t* beta_fg, std::int32_t* beta_bg) {
  if (!configured_) return IntStatus::kNotConfigured;
  if (steps == 0) return IntStatus::kZeroSteps;
  if (steps > kMaxStyleSteps) return IntStatus::kTooManySteps;
  style_fg_.reset();
  style_fg_.run_sequence(fg_emb, steps, kFgEmbedding, hs_.data());
  att_fg_.run(hs_.data(), steps, kStyleFgHidden, v, beta_fg);
  style_bg_.reset();
  style_bg_.run_sequence(bg_emb, steps, kBgEmbedding, hs_.data());
  att_bg_.run(hs_.data(), steps, kStyleBgHidden, v + kStyleFgHidden, beta_bg);
  std::array<std::int16_t, kStyleClasses> lq{};
  cls_.run(v, lq.data());
  for (std::size_t k = 0; k < kStyleClasses; ++k) logits[k] = static_cast<float>(lq[k]) * io_[kIoLogitScale];
  return IntStatus::kOk;
}

IntStatus IntNetworks::action(const std::int8_t* v, const std::int8_t* fg_emb, const std::int8_t* bg_emb,
                              const float* current, float* next) {
  if (!configured_) return IntStatus::kNotConfigured;
  return action_.action(v, fg_emb, bg_emb, current, next);
}

IntStatus IntActionNet::configure(const QuantModels& q, qnn::Path path) {
  configured_ = false;
  // MLP 1 reads [v, FG emb, BG emb] as the shipped encoders and style network write them: one int8
  // tensor of scale 1/128, zero point 0 (models/nets/README.md, "Integer chaining"). A network
  // quantised for any other input scale would misread them.
  const float h = q.io[kIoHScale], hz = q.io[kIoHZp], cs = q.io[kIoCtxScale], cz = q.io[kIoCtxZp],
              as = q.io[kIoActionScale];
  if (!(h == 1.0f / 128.0f && hz == 0.0f) || !std::isfinite(cs) || !(cs > 0.0f) || !std::isfinite(as) ||
      !(as > 0.0f) || !std::isfinite(cz) || cz != std::round(cz) || cz < -128.0f || cz > 127.0f ||
      q.m1a.meta[kFcInZp] != 0) {
    failed_layer_ = "io";
    layer_status_ = qnn::Status::kScaleNotPositive;
    return IntStatus::kLayerRefused;
  }
  const LayerStep steps[] = {
      {"m1a", m1a_.configure(fc_params(q.m1a), m1a_buf_.memory(), path)},
      {"m1b", m1b_.configure(fc_params(q.m1b), m1b_buf_.memory(), path)},
      {"m2a", m2a_.configure(fc_params(q.m2a), m2a_buf_.memory(), path)},
      {"m2b", m2b_.configure(fc_params(q.m2b), m2b_buf_.memory(), path)},
  };
  if (!all_configured(steps, failed_layer_, layer_status_)) return IntStatus::kLayerRefused;
  // The runtime's chaining assumption: the action's change is an int16 output.
  if (m2b_.output_type() != qnn::OutputType::kInt16) {
    failed_layer_ = "m2b";
    layer_status_ = qnn::Status::kActivationRange;
    return IntStatus::kLayerRefused;
  }
  ctx_scale_ = cs;
  ctx_zp_ = static_cast<std::int32_t>(cz);
  action_scale_ = as;
  layer_status_ = qnn::Status::kOk;
  failed_layer_ = "";
  configured_ = true;
  return IntStatus::kOk;
}

IntStatus IntActionNet::action(const std::int8_t* v, const std::int8_t* fg_emb, const std::int8_t* bg_emb,
                               const float* current, float* next) {
  if (!configured_) return IntStatus::kNotConfigured;
  for (std::size_t k = 0; k < kActionDim; ++k)
    if (!std::isfinite(current[k])) return IntStatus::kBadInput;
  for (std::size_t k = 0; k < kStyleFeature; ++k) ctx_in_[k] = v[k];
  for (std::size_t k = 0; k < kFgEmbedding; ++k) ctx_in_[kStyleFeature + k] = fg_emb[k];
  for (std::size_t k = 0; k < kBgEmbedding; ++k) ctx_in_[kStyleFeature + kFgEmbedding + k] = bg_emb[k];
  m1a_.run(ctx_in_.data(), hid1_.data());
  m1b_.run(hid1_.data(), act_in_.data());  // context lands in the first 64 entries of MLP 2's input
  for (std::size_t k = 0; k < kActionDim; ++k) act_in_[kContextDim + k] = quantize(current[k], ctx_scale_, ctx_zp_);
  m2a_.run(act_in_.data(), hid2_.data());
  std::array<std::int16_t, kActionDim> out{};
  m2b_.run(hid2_.data(), out.data());
  // MLP 2 gives the change of the action; it is added to the exact (float) current action, not to
  // its int8 copy on MLP 2's input, so the step keeps the input's precision.
  for (std::size_t k = 0; k < kActionDim; ++k) next[k] = current[k] + static_cast<float>(out[k]) * action_scale_;
  return IntStatus::kOk;
}

}  // namespace imitfilm::models::nets
