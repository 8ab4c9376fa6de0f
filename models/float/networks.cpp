#include "models/float/networks.hpp"

namespace imitfilm::models::fl {

const char* to_string(NetStatus s) {
  switch (s) {
    case NetStatus::kOk: return "ok";
    case NetStatus::kZeroSteps: return "the style network needs at least one snippet";
    case NetStatus::kTooManySteps: return "more snippets than kMaxStyleSteps";
  }
  return "unknown";
}

NetStatus style_forward(const StyleNetwork& net, const float* fg_emb, const float* bg_emb, std::size_t steps,
                        StyleWorkspace& ws, float* v, float* probs) {
  if (steps == 0) return NetStatus::kZeroSteps;
  if (steps > kMaxStyleSteps) return NetStatus::kTooManySteps;
  std::array<float, kStyleBgHidden> h{};
  std::array<float, kStyleBgHidden> c{};
  lstm_sequence(net.fg.view(), fg_emb, steps, kFgEmbedding, h.data(), c.data(), ws.fg_hs.data(), ws.gates.data());
  attention_pool(net.fg_attention.w.data(), net.fg_attention.b, kStyleFgHidden, ws.fg_hs.data(), steps,
                 kStyleFgHidden, v, ws.beta_fg.data());
  h.fill(0.0f);
  c.fill(0.0f);
  lstm_sequence(net.bg.view(), bg_emb, steps, kBgEmbedding, h.data(), c.data(), ws.bg_hs.data(), ws.gates.data());
  attention_pool(net.bg_attention.w.data(), net.bg_attention.b, kStyleBgHidden, ws.bg_hs.data(), steps,
                 kStyleBgHidden, v + kStyleFgHidden, ws.beta_bg.data());
  std::array<float, kStyleClasses> logits{};
  net.classifier.forward(v, logits.data());
  softmax(logits.data(), kStyleClasses, probs);
  return NetStatus::kOk;
}

void action_context(const ActionNetwork& net, const float* v, const float* fg_emb, const float* bg_emb,
                    float* context) {
  std::array<float, kContextIn> in{};
  for (std::size_t k = 0; k < kStyleFeature; ++k) in[k] = v[k];
  for (std::size_t k = 0; k < kFgEmbedding; ++k) in[kStyleFeature + k] = fg_emb[k];
  for (std::size_t k = 0; k < kBgEmbedding; ++k) in[kStyleFeature + kFgEmbedding + k] = bg_emb[k];
  std::array<float, kContextHidden> hid{};
  net.mlp1_a.forward(in.data(), hid.data());
  relu(hid.data(), hid.size());
  net.mlp1_b.forward(hid.data(), context);
}

void action_next(const ActionNetwork& net, const float* context, const float* action, float* next_action) {
  std::array<float, kActionIn> in{};
  for (std::size_t k = 0; k < kContextDim; ++k) in[k] = context[k];
  for (std::size_t k = 0; k < kActionDim; ++k) in[kContextDim + k] = action[k];
  std::array<float, kActionHidden> hid{};
  net.mlp2_a.forward(in.data(), hid.data());
  relu(hid.data(), hid.size());
  net.mlp2_b.forward(hid.data(), next_action);
  // Residual: MLP 2 outputs the change of the action over one snippet (models/float/README.md).
  for (std::size_t k = 0; k < kActionDim; ++k) next_action[k] += action[k];
}

}  // namespace imitfilm::models::fl
