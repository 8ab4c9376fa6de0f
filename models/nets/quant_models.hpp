#pragma once
// The shipped networks in the integer semantics of kernels/qnn (kernels/qnn/README.md), as the
// model blob of kind kQuantized carries them (NETS-010): int8 weights, int32 biases, Q31
// multipliers and exponents, zero points, cell shifts, and the float scales of the network's
// inputs and outputs. One tensor table (for_each_tensor) for the writer and the reader.

#include <array>
#include <cstddef>
#include <cstdint>

#include "models/float/config.hpp"

namespace imitfilm::models::nets {

// meta of a fully connected layer
enum FcMeta : std::size_t { kFcInZp, kFcOutZp, kFcOutInt16, kFcRelu, kFcMetaCount };
template <std::size_t In, std::size_t Out>
struct QFc {
  static constexpr std::size_t kIn = In;
  static constexpr std::size_t kOut = Out;
  std::array<std::int8_t, Out * In> w{};
  std::array<std::int32_t, Out> bias{};
  std::array<std::int32_t, Out> mult{};
  std::array<std::int32_t, Out> exp{};
  std::array<std::int32_t, kFcMetaCount> meta{};
};

enum LstmMeta : std::size_t { kLstmInZp, kLstmHZp, kLstmCellShift, kLstmHMult, kLstmHExp, kLstmMetaCount };
template <std::size_t In, std::size_t H>
struct QLstm {
  static constexpr std::size_t kIn = In;
  static constexpr std::size_t kHidden = H;
  std::array<std::int8_t, 4 * H * In> wx{};
  std::array<std::int32_t, 4 * H> bias{};
  std::array<std::int32_t, 4 * H> mx{};
  std::array<std::int32_t, 4 * H> ex{};
  std::array<std::int8_t, 4 * H * H> wh{};
  std::array<std::int32_t, 4 * H> mh{};
  std::array<std::int32_t, 4 * H> eh{};
  std::array<std::int32_t, kLstmMetaCount> meta{};
};

enum AttMeta : std::size_t { kAttScoreBias, kAttScoreMult, kAttScoreExp, kAttInZp, kAttOutMult, kAttOutExp, kAttOutZp, kAttMetaCount };
template <std::size_t H>
struct QAtt {
  std::array<std::int8_t, H> w{};
  std::array<std::int32_t, kAttMetaCount> meta{};
};

// Real-valued scales of the tensors that cross the network boundary.
enum Io : std::size_t {
  kIoFgScale, kIoFgZp,          // FG features (6 per frame) -> int8
  kIoBgScale, kIoBgZp,          // BG motion field (128 per frame) -> int8
  kIoHScale, kIoHZp,            // every LSTM hidden state, embedding and style feature v
  kIoCtxScale, kIoCtxZp,        // MLP 2 input: context (64) and current action (7) share it
  kIoLogitScale,                // classifier logits, int16
  kIoActionScale,               // next action, int16
  kIoCount
};

struct QuantModels {
  QLstm<kFgFeature, kFgEmbedding> fg_enc;
  QLstm<kBgFeature, kBgEmbedding> bg_enc;
  QLstm<kFgEmbedding, kStyleFgHidden> style_fg;
  QLstm<kBgEmbedding, kStyleBgHidden> style_bg;
  QAtt<kStyleFgHidden> att_fg;
  QAtt<kStyleBgHidden> att_bg;
  QFc<kStyleFeature, kStyleClasses> cls;
  QFc<kContextIn, kContextHidden> m1a;
  QFc<kContextHidden, kContextDim> m1b;
  QFc<kActionIn, kActionHidden> m2a;
  QFc<kActionHidden, kActionDim> m2b;
  std::array<float, kIoCount> io{};
};

enum class QType : std::uint8_t { kI8, kI32, kF32 };

namespace detail {
struct Name {
  char s[24];
  Name(const char* a, const char* b) {
    std::size_t k = 0;
    for (const char* p = a; *p != 0 && k < 22; ++p) s[k++] = *p;
    for (const char* p = b; *p != 0 && k < 23; ++p) s[k++] = *p;
    s[k] = 0;
  }
};
template <class F, std::size_t N>
void arr(F& f, const char* pre, const char* suf, std::array<std::int8_t, N>& a, std::size_t d0, std::size_t d1) {
  f(Name(pre, suf).s, QType::kI8, static_cast<void*>(a.data()), static_cast<std::uint32_t>(d0), static_cast<std::uint32_t>(d1));
}
template <class F, std::size_t N>
void arr(F& f, const char* pre, const char* suf, std::array<std::int32_t, N>& a) {
  f(Name(pre, suf).s, QType::kI32, static_cast<void*>(a.data()), static_cast<std::uint32_t>(N), 1u);
}
template <class F, std::size_t In, std::size_t Out>
void visit(F& f, const char* pre, QFc<In, Out>& l) {
  arr(f, pre, ".w", l.w, Out, In);
  arr(f, pre, ".bias", l.bias);
  arr(f, pre, ".mult", l.mult);
  arr(f, pre, ".exp", l.exp);
  arr(f, pre, ".meta", l.meta);
}
template <class F, std::size_t In, std::size_t H>
void visit(F& f, const char* pre, QLstm<In, H>& l) {
  arr(f, pre, ".wx", l.wx, 4 * H, In);
  arr(f, pre, ".bias", l.bias);
  arr(f, pre, ".mx", l.mx);
  arr(f, pre, ".ex", l.ex);
  arr(f, pre, ".wh", l.wh, 4 * H, H);
  arr(f, pre, ".mh", l.mh);
  arr(f, pre, ".eh", l.eh);
  arr(f, pre, ".meta", l.meta);
}
template <class F, std::size_t H>
void visit(F& f, const char* pre, QAtt<H>& l) {
  arr(f, pre, ".w", l.w, H, 1);
  arr(f, pre, ".meta", l.meta);
}
}  // namespace detail

// The action network's tensors alone (NETS-011): q.m1a, q.m1b, q.m2a, q.m2b and q.io, the tail of
// the full table below with the very names and shapes, so an action blob is a subset of a full
// quantised blob (a full blob read as an action blob gives its action network).
template <class F>
void for_each_action_tensor(QuantModels& m, F&& f) {
  detail::visit(f, "q.m1a", m.m1a);
  detail::visit(f, "q.m1b", m.m1b);
  detail::visit(f, "q.m2a", m.m2a);
  detail::visit(f, "q.m2b", m.m2b);
  f("q.io", QType::kF32, static_cast<void*>(m.io.data()), static_cast<std::uint32_t>(kIoCount), 1u);
}

// The tensors a style feature v comes from: the encoders, the style network and its classifier
// (the head of the full table below; style_models_digest, NETS-031, reads these).
template <class F>
void for_each_style_tensor(QuantModels& m, F&& f) {
  detail::visit(f, "q.fg_enc", m.fg_enc);
  detail::visit(f, "q.bg_enc", m.bg_enc);
  detail::visit(f, "q.style_fg", m.style_fg);
  detail::visit(f, "q.style_bg", m.style_bg);
  detail::visit(f, "q.att_fg", m.att_fg);
  detail::visit(f, "q.att_bg", m.att_bg);
  detail::visit(f, "q.cls", m.cls);
}

// Calls f(name, QType, void* data, dim0, dim1) for every tensor, always in the same order.
template <class F>
void for_each_tensor(QuantModels& m, F&& f) {
  for_each_style_tensor(m, f);
  for_each_action_tensor(m, f);
}

}  // namespace imitfilm::models::nets
