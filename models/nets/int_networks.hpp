#pragma once
// The integer runtime networks (NETS-020..NETS-024): the shipped models on kernels/qnn layers,
// configured once from QuantModels (a blob). Flight core: every buffer lives inside the object
// (about 1 MiB with the padded weights; give it static storage), nothing is allocated, every run is
// bounded by the compile-time sizes.

#include <array>
#include <cstddef>
#include <cstdint>

#include "kernels/qnn/attention.hpp"
#include "kernels/qnn/fc.hpp"
#include "kernels/qnn/lstm.hpp"
#include "models/nets/quant_models.hpp"

namespace imitfilm::models::nets {

enum class IntStatus : std::uint8_t {
  kOk,
  kNotConfigured,   // run before a successful configure()
  kLayerRefused,    // configure(): a qnn layer refused its parameters (see layer_status())
  kZeroSteps,       // the style network needs at least one snippet
  kTooManySteps,    // more than kMaxStyleSteps snippets
  kBadInput,        // a non-finite input value
};
const char* to_string(IntStatus s);

// The action imitation network alone (MLP 1 on [v, FG emb, BG emb], MLP 2 on [context, current
// action], residual output; NETS-020, NETS-025). IntNetworks holds one for the shipped network; the
// flight core may configure more of them from other blobs (film/app: the scratch baseline's per-segment
// action networks) while the encoders and the style network stay the shipped ones. Its input
// [v, FG emb, BG emb] is in the shipped hidden-state quantisation (scale 1/128, zero point 0), which
// configure() insists on. About 47 KiB (padded weights).
class IntActionNet {
 public:
  // Uses q.m1a, q.m1b, q.m2a, q.m2b and q.io (hidden, context and action scales); the other layers
  // of q are not looked at.
  IntStatus configure(const QuantModels& q, qnn::Path path = qnn::best_path());
  qnn::Status layer_status() const { return layer_status_; }
  const char* failed_layer() const { return failed_layer_; }
  bool configured() const { return configured_; }
  IntStatus action(const std::int8_t* v, const std::int8_t* fg_emb, const std::int8_t* bg_emb, const float* current,
                   float* next);

 private:
  qnn::FcBuffers<kContextIn, kContextHidden> m1a_buf_;
  qnn::FcBuffers<kContextHidden, kContextDim> m1b_buf_;
  qnn::FcBuffers<kActionIn, kActionHidden> m2a_buf_;
  qnn::FcBuffers<kActionHidden, kActionDim> m2b_buf_;
  qnn::FullyConnected m1a_, m1b_, m2a_, m2b_;
  std::array<std::int8_t, kContextIn> ctx_in_{};
  std::array<std::int8_t, kContextHidden> hid1_{};
  std::array<std::int8_t, kActionIn> act_in_{};
  std::array<std::int8_t, kActionHidden> hid2_{};
  float ctx_scale_ = 0.0f, action_scale_ = 0.0f;
  std::int32_t ctx_zp_ = 0;
  qnn::Status layer_status_ = qnn::Status::kNotConfigured;
  const char* failed_layer_ = "";
  bool configured_ = false;
};

class IntNetworks {
 public:
  IntStatus configure(const QuantModels& q, qnn::Path path = qnn::best_path());
  qnn::Status layer_status() const { return layer_status_; }
  const char* failed_layer() const { return failed_layer_; }

  // One snippet (8 frames x 6 / x 128 floats, frame-major) -> int8 embedding (scale io[kIoHScale]).
  IntStatus encode_fg(const float* frames, std::int8_t* embedding);
  IntStatus encode_bg(const float* frames, std::int8_t* embedding);

  // steps snippet embeddings (rows of 32 / 64 int8) -> style feature v (96 int8) and the 5 logits
  // (dequantised); beta_fg / beta_bg (optional, steps each) receive the attention weights in Q0.15.
  IntStatus style(const std::int8_t* fg_emb, const std::int8_t* bg_emb, std::size_t steps, std::int8_t* v,
                  float* logits, std::int32_t* beta_fg = nullptr, std::int32_t* beta_bg = nullptr);

  // MLP 1 on [v, FG embedding, BG embedding] then MLP 2 on [context, current action] -> next action.
  IntStatus action(const std::int8_t* v, const std::int8_t* fg_emb, const std::int8_t* bg_emb, const float* current,
                   float* next);

  // The shipped action network inside (for a caller that picks between it and others).
  IntActionNet& action_net() { return action_; }

  float hidden_scale() const { return io_[kIoHScale]; }
  std::int32_t hidden_zero_point() const { return static_cast<std::int32_t>(io_[kIoHZp]); }

 private:
  IntStatus encode(qnn::Lstm& l, const float* frames, std::size_t dim, float scale, std::int32_t zp, std::int8_t* emb);

  qnn::LstmBuffers<kFgFeature, kFgEmbedding> fg_enc_buf_;
  qnn::LstmBuffers<kBgFeature, kBgEmbedding> bg_enc_buf_;
  qnn::LstmBuffers<kFgEmbedding, kStyleFgHidden> style_fg_buf_;
  qnn::LstmBuffers<kBgEmbedding, kStyleBgHidden> style_bg_buf_;
  qnn::AttentionBuffers<kStyleFgHidden, kMaxStyleSteps> att_fg_buf_;
  qnn::AttentionBuffers<kStyleBgHidden, kMaxStyleSteps> att_bg_buf_;
  qnn::FcBuffers<kStyleFeature, kStyleClasses> cls_buf_;
  qnn::Lstm fg_enc_, bg_enc_, style_fg_, style_bg_;
  qnn::AttentionPooling att_fg_, att_bg_;
  qnn::FullyConnected cls_;
  IntActionNet action_;
  // Work arrays.
  std::array<std::int8_t, kSnippetLen * kBgFeature> xq_{};
  std::array<std::int8_t, kMaxStyleSteps * kStyleBgHidden> hs_{};
  std::array<float, kIoCount> io_{};
  qnn::Status layer_status_ = qnn::Status::kNotConfigured;
  const char* failed_layer_ = "";
  bool configured_ = false;
};

}  // namespace imitfilm::models::nets
