#pragma once
// Fully connected layer, int8 in, int8 or int16 out (kernels/qnn/README.md, QNN-001..QNN-006).
//
//   acc[o] = bias[o] + sum_i W[o][i] * (x[i] - input_zero_point)          (exact, int32)
//   y[o]   = clamp(output_zero_point + requant(acc[o], M[o], e[o]), lo, hi)  (fixedpoint.hpp)
//
// The zero-point term is folded into the bias at configure(): bias'[o] = bias[o] - zx * sum_i W[o][i],
// so the run-time loop is a plain int8 GEMV. configure() checks everything; run() checks nothing but
// that configure() succeeded.

#include <array>
#include <cstddef>
#include <cstdint>

#include "kernels/qnn/kernels.hpp"
#include "kernels/qnn/path.hpp"
#include "kernels/qnn/status.hpp"

namespace imitfilm::qnn {

enum class OutputType : std::uint8_t { kInt8, kInt16 };

// Longest input row: keeps |bias| + in * 127 * 255 and every partial sum of every path inside int32.
constexpr std::size_t kMaxFcIn = 16384;
constexpr std::int32_t kMaxAbsBias = 1 << 30;

struct FcParams {
  std::size_t in = 0;
  std::size_t out = 0;
  const std::int8_t* weights = nullptr;     // row-major out x in, unpadded, each in [-127, 127]
  const std::int32_t* bias = nullptr;       // out values (scale s_x * s_w[o], zero point 0); null = 0
  const std::int32_t* multiplier = nullptr; // out Q31 multipliers in [2^30, 2^31)
  const std::int32_t* exponent = nullptr;   // out exponents in [-31, 15]: real = M * 2^(e - 31)
  std::int32_t input_zero_point = 0;        // [-128, 127]
  std::int32_t output_zero_point = 0;       // [-128, 127] for int8 outputs, 0 for int16 outputs
  OutputType output_type = OutputType::kInt8;
  bool relu = false;                        // clamp below at the output zero point
};

// Non-owning view of the caller's buffers; made by FcBuffers<>::memory().
struct FcMemory {
  std::int8_t* weights = nullptr;   // max_out * padded_cols(max_in)
  std::int8_t* input = nullptr;     // 2 * padded_cols(max_in): the zero-padded copy of x, then (fused
                                    // x86 paths) |x| or x XOR 0x80
  std::int32_t* bias = nullptr;     // max_out each, from here on
  std::int32_t* multiplier = nullptr;
  std::int32_t* left_shift = nullptr;
  std::int32_t* right_shift = nullptr;
  std::int32_t* acc = nullptr;
  std::int32_t* out32 = nullptr;
  std::size_t max_in = 0;
  std::size_t max_out = 0;
};

// Storage sized at compile time; place it statically or in an init-time arena.
template <std::size_t kMaxIn, std::size_t kMaxOut>
struct FcBuffers {
  static_assert(kMaxIn > 0 && kMaxOut > 0 && kMaxIn <= kMaxFcIn, "FC capacity");
  static constexpr std::size_t kStride = padded_cols(kMaxIn);
  alignas(64) std::array<std::int8_t, kMaxOut * kStride> weights{};
  alignas(64) std::array<std::int8_t, 2 * kStride> input{};
  alignas(32) std::array<std::int32_t, kMaxOut> bias{};
  alignas(32) std::array<std::int32_t, kMaxOut> multiplier{};
  alignas(32) std::array<std::int32_t, kMaxOut> left_shift{};
  alignas(32) std::array<std::int32_t, kMaxOut> right_shift{};
  alignas(32) std::array<std::int32_t, kMaxOut> acc{};
  alignas(32) std::array<std::int32_t, kMaxOut> out32{};

  FcMemory memory() {
    return FcMemory{weights.data(), input.data(), bias.data(), multiplier.data(), left_shift.data(),
                    right_shift.data(), acc.data(), out32.data(), kMaxIn, kMaxOut};
  }
};

// Checks one multiplier / exponent pair (shared with the LSTM's own requantisations).
Status check_multiplier(std::int32_t multiplier, std::int32_t exponent);

class FullyConnected {
 public:
  // Validates p against the buffers, copies the weights into the padded layout and folds the input
  // zero point into the bias. Nothing is kept from p's arrays afterwards.
  Status configure(const FcParams& p, const FcMemory& mem, Path path = best_path());

  // x holds in() values; y receives out() values. kNotConfigured (or a type mismatch: kActivationRange)
  // are the only errors.
  Status run(const std::int8_t* x, std::int8_t* y);
  Status run(const std::int8_t* x, std::int16_t* y);

  // The requantised outputs as int32 (already clamped to the output type); used by the LSTM.
  Status run_raw(const std::int8_t* x, const std::int32_t*& out32);

  bool configured() const { return configured_; }
  std::size_t in() const { return in_; }
  std::size_t out() const { return out_; }
  std::size_t stride() const { return stride_; }
  Path path() const { return path_; }
  OutputType output_type() const { return type_; }
  const std::int8_t* padded_weights() const { return mem_.weights; }
  const std::int32_t* folded_bias() const { return mem_.bias; }

 private:
  void compute(const std::int8_t* x);

  // The fused x86 kernels (AVX2, AVX-VNNI; kernels/qnn/fc_x86_fused.inc), chosen at configure();
  // null on every other path, which runs compute() (copy, gemv_acc, requant, narrowing loop).
  using Fused8 = void (*)(const detail::FusedFc&, const std::int8_t*, std::int8_t*);
  using Fused16 = void (*)(const detail::FusedFc&, const std::int8_t*, std::int16_t*);
  using Fused32 = void (*)(const detail::FusedFc&, const std::int8_t*, std::int32_t*);
  Fused8 fused8_ = nullptr;
  Fused16 fused16_ = nullptr;
  Fused32 fused32_ = nullptr;
  detail::FusedFc fused_{};

  FcMemory mem_{};
  detail::Requant rq_{};
  std::size_t in_ = 0;
  std::size_t out_ = 0;
  std::size_t stride_ = 0;
  Path path_ = Path::kScalar;
  OutputType type_ = OutputType::kInt8;
  bool configured_ = false;
};

}  // namespace imitfilm::qnn
