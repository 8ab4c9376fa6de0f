#pragma once
// The per-path inner kernels behind the layers (internal to qnn; tests call them directly to compare
// paths and to show what a -128 weight breaks). Layout: W is row-major rows x stride int8, stride a
// multiple of kRowAlignBytes, the padding columns zero; x holds stride int8 values, its padding zero.

#include <cstddef>
#include <cstdint>

#include "kernels/qnn/path.hpp"

namespace imitfilm {
namespace qnn {

// Rows of W and the input vector are padded to this many bytes (one AVX2 register).
constexpr std::size_t kRowAlignBytes = 32;

constexpr std::size_t padded_cols(std::size_t cols) {
  return (cols + kRowAlignBytes - 1) / kRowAlignBytes * kRowAlignBytes;
}

namespace detail {

// acc[r] = bias[r] + sum_k W[r][k] * x[k], exact in int32 (the caller guarantees no overflow).
// Exactness needs W in [-127, 127] on the SIMD paths (kernels/qnn/README.md, "Why not -128").
void gemv_acc_scalar(const std::int8_t* w, std::size_t rows, std::size_t stride, const std::int8_t* x,
                     const std::int32_t* bias, std::int32_t* acc);
void gemv_acc_sse41(const std::int8_t* w, std::size_t rows, std::size_t stride, const std::int8_t* x,
                    const std::int32_t* bias, std::int32_t* acc);
void gemv_acc_avx2(const std::int8_t* w, std::size_t rows, std::size_t stride, const std::int8_t* x,
                   const std::int32_t* bias, std::int32_t* acc);
// AVX-VNNI computes bias[r] + sum_k W[r][k] * (x[k] + 128): its caller folds -128 * rowsum into bias.
void gemv_acc_avxvnni(const std::int8_t* w, std::size_t rows, std::size_t stride, const std::int8_t* x,
                      const std::int32_t* bias, std::int32_t* acc);
void gemv_acc_neon(const std::int8_t* w, std::size_t rows, std::size_t stride, const std::int8_t* x,
                   const std::int32_t* bias, std::int32_t* acc);

// Per-channel requantisation parameters, one entry per output (kernels/qnn/fixedpoint.hpp).
struct Requant {
  const std::int32_t* multiplier;
  const std::int32_t* left_shift;
  const std::int32_t* right_shift;
  std::int32_t zero_point;
  std::int32_t lo;  // clamp, after the zero point is added (ReLU: lo = zero_point)
  std::int32_t hi;
};

// out[r] = fx::requantize(acc[r], ...), already clamped to [lo, hi].
void requant_scalar(const std::int32_t* acc, std::size_t n, const Requant& q, std::int32_t* out);
void requant_avx2(const std::int32_t* acc, std::size_t n, const Requant& q, std::int32_t* out);
void requant_neon(const std::int32_t* acc, std::size_t n, const Requant& q, std::int32_t* out);

// The fused x86 FC (kernels/qnn/fc_x86_fused.inc): one call per layer does GEMV, requantisation,
// narrowing and the store, 8 output rows per pass, reading x in place. Prepared by configure().
struct FusedFc {
  const std::int8_t* w;       // rows x stride, the standard padded layout
  const std::int32_t* bias;   // rows entries, folded for the path (AVX-VNNI: -(zx + 128) * rowsum)
  Requant q;                  // rows entries each
  std::int8_t* scratch;       // 32 bytes, zero past `in`: the input copy, used only when in < 32
  std::size_t rows;
  std::size_t stride;
  std::size_t in;
  bool any_left_shift;        // false: every left shift is 0 and sat_shl is skipped (it is the identity)
  // VPSHUFB masks moving the 32 bytes ending at x + in down by 32 - in % 32 (in >= 32, in % 32 != 0):
  // tail = shuffle(L, tail_a) | shuffle(swap_halves(L), tail_b). 0x80 lanes give 0.
  std::uint8_t tail_a[32];
  std::uint8_t tail_b[32];
};

// Fills the tail masks of f for f.in (configure() calls it; kernels_scalar.cpp, no ISA needed).
void prepare_fused_tail(FusedFc& f);

// y[r] for r < rows: int8 / int16 outputs, or the int32 requantised values (run_raw).
void fc_fused_avx2(const FusedFc& f, const std::int8_t* x, std::int8_t* y);
void fc_fused_avx2(const FusedFc& f, const std::int8_t* x, std::int16_t* y);
void fc_fused_avx2(const FusedFc& f, const std::int8_t* x, std::int32_t* y);
// AVX-VNNI: same, with VPDPBUSD on x XOR 0x80 (the bias carries the -128 * rowsum term).
void fc_fused_avxvnni(const FusedFc& f, const std::int8_t* x, std::int8_t* y);
void fc_fused_avxvnni(const FusedFc& f, const std::int8_t* x, std::int16_t* y);
void fc_fused_avxvnni(const FusedFc& f, const std::int8_t* x, std::int32_t* y);

// The LSTM pointwise stage (kernels/qnn/README.md rule 8) on AVX2 for whole groups of 8 units:
// pre = sat16(gx + gh) (gx, gh: the two FCs' int16-clamped outputs as int32, 4 * hidden rows),
// the four gate tables, the cell update, tanh of the cell and the int8 requantisation of h.
// Updates c[u] and h[u] for u < hidden / 8 * 8 and returns that count; the caller finishes the
// remaining units with the scalar definition. Bit-identical to lstm_unit + fx::requantize.
struct LstmPointwise {
  const std::int16_t* sigmoid;  // the 513-entry tables (lut.hpp)
  const std::int16_t* tanh;
  std::size_t hidden;
  int cell_shift;
  std::int32_t h_multiplier;
  int h_left;
  int h_right;
  std::int32_t h_zero_point;
};
std::size_t lstm_pointwise_avx2(const LstmPointwise& p, const std::int32_t* gx, const std::int32_t* gh,
                                std::int16_t* c, std::int8_t* h);

// Dispatch on a path known to be available (the layers check at configure()).
void gemv_acc(Path p, const std::int8_t* w, std::size_t rows, std::size_t stride, const std::int8_t* x,
              const std::int32_t* bias, std::int32_t* acc);
void requant(Path p, const std::int32_t* acc, std::size_t n, const Requant& q, std::int32_t* out);

// The GPU path lives in imitfilm_qnn_cuda, which the flight core must not depend on; it registers
// itself here. One call does the GEMV and the requantisation for one layer on the device.
struct CudaBackend {
  // Returns false when the device reported an error (the CUDA path then falls back to nothing:
  // outputs are left unwritten and the caller sees the false).
  bool (*fc)(const std::int8_t* w, std::size_t rows, std::size_t stride, const std::int8_t* x,
             const std::int32_t* bias, const Requant& q, std::int32_t* out);
  std::size_t max_weight_bytes;  // device buffers are sized once, at registration
  std::size_t max_rows;
};
void set_cuda_backend(const CudaBackend* backend);
const CudaBackend* cuda_backend();

}  // namespace detail
}  // namespace qnn
}  // namespace imitfilm
