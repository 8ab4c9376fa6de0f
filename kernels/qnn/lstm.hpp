#pragma once
// LSTM in the 8x8->16 scheme (kernels/qnn/README.md, "LSTM", QNN-010..QNN-014). Gate order i, f, g, o
// (PyTorch), rows r = gate * hidden + unit.
//
//   pre[r] = sat16(FCx(x)[r] + FCh(h)[r])   both FCs requantise to int16 Q3.12, the add saturates
//   i, f, o = sigmoid(pre) Q0.15; g = tanh(pre) Q0.15          (513-entry tables, interpolated)
//   c = sat16(rdbpot(f * c, 15) + rdbpot(i * g, 30 - k))        int16, real = c * 2^-k
//   h = requant(o * tanh(c), M_h, e_h) + z_h                    int8, o * tanh(c) in Q30

#include <array>
#include <cstddef>
#include <cstdint>

#include "kernels/qnn/fc.hpp"

namespace imitfilm::qnn {

struct LstmParams {
  std::size_t in = 0;
  std::size_t hidden = 0;
  // Input part: 4*hidden x in, bias (b_ih + b_hh at scale s_x * s_wx[r]), multipliers s_x*s_wx[r]/2^-12.
  const std::int8_t* input_weights = nullptr;
  const std::int32_t* bias = nullptr;
  const std::int32_t* input_multiplier = nullptr;
  const std::int32_t* input_exponent = nullptr;
  // Recurrent part: 4*hidden x hidden, multipliers s_h*s_wh[r]/2^-12, no bias.
  const std::int8_t* recurrent_weights = nullptr;
  const std::int32_t* recurrent_multiplier = nullptr;
  const std::int32_t* recurrent_exponent = nullptr;
  std::int32_t input_zero_point = 0;
  std::int32_t hidden_zero_point = 0;  // h is int8 with scale s_h and this zero point
  int cell_shift = 11;                 // k in [0, 15]: cell real value = c * 2^-k
  std::int32_t hidden_multiplier = 0;  // 2^-30 / s_h as multiplier and exponent
  std::int32_t hidden_exponent = 0;
};

struct LstmMemory {
  FcMemory input_fc;
  FcMemory recurrent_fc;
  std::int8_t* h = nullptr;     // max_hidden
  std::int16_t* c = nullptr;    // max_hidden
  std::int16_t* pre = nullptr;  // 4 * max_hidden
  std::size_t max_in = 0;
  std::size_t max_hidden = 0;
};

template <std::size_t kMaxIn, std::size_t kMaxHidden>
struct LstmBuffers {
  FcBuffers<kMaxIn, 4 * kMaxHidden> input_fc;
  FcBuffers<kMaxHidden, 4 * kMaxHidden> recurrent_fc;
  std::array<std::int8_t, kMaxHidden> h{};
  std::array<std::int16_t, kMaxHidden> c{};
  std::array<std::int16_t, 4 * kMaxHidden> pre{};

  LstmMemory memory() {
    return LstmMemory{input_fc.memory(), recurrent_fc.memory(), h.data(), c.data(), pre.data(), kMaxIn,
                      kMaxHidden};
  }
};

class Lstm {
 public:
  Status configure(const LstmParams& p, const LstmMemory& mem, Path path = best_path());

  // Back to h = z_h (real 0), c = 0.
  void reset();

  // One step; the new hidden state is hidden() (hidden() values, int8). x holds in() values.
  Status step(const std::int8_t* x);

  // steps inputs, x_t at xs + t * x_stride; writes every h_t to hs + t * hidden() when hs is given.
  // Starts from the current state (call reset() first for a fresh sequence).
  Status run_sequence(const std::int8_t* xs, std::size_t steps, std::size_t x_stride, std::int8_t* hs);

  const std::int8_t* hidden_state() const { return mem_.h; }
  const std::int16_t* cell_state() const { return mem_.c; }
  std::size_t in() const { return in_; }
  std::size_t hidden() const { return hidden_; }
  bool configured() const { return configured_; }

 private:
  FullyConnected fcx_;
  FullyConnected fch_;
  LstmMemory mem_{};
  std::size_t in_ = 0;
  std::size_t hidden_ = 0;
  int cell_shift_ = 0;
  std::int32_t h_zp_ = 0;
  std::int32_t h_mult_ = 0;
  int h_left_ = 0;
  int h_right_ = 0;
  bool pointwise_avx2_ = false;  // whole groups of 8 units by detail::lstm_pointwise_avx2
  bool configured_ = false;
};

}  // namespace imitfilm::qnn
