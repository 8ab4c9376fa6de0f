// x86 AVX-VNNI GEMV (VEX-encoded VPDPBUSD on 256-bit registers; compiled with -mavx2 -mavxvnni for
// this file only; called only when __builtin_cpu_supports("avxvnni")).
//
// VPDPBUSD multiplies unsigned by signed bytes and adds each group of four products straight into an
// int32 lane, with no int16 intermediate and no saturation. The input is made unsigned by flipping
// its sign bit (u = x + 128); configure() folds the -128 * rowsum correction into this path's bias,
// so the result is the same exact int32 accumulator as every other path's. (Unlike the pair schemes,
// this one would even be exact for -128 weights; the [-127, 127] rule stays for the other paths.)
#include <immintrin.h>

#include <cstring>

#include "kernels/qnn/fixedpoint.hpp"
#include "kernels/qnn/kernels.hpp"

namespace imitfilm::qnn::detail {

namespace {
inline std::int32_t hsum(__m256i v) {
  __m128i s = _mm_add_epi32(_mm256_castsi256_si128(v), _mm256_extracti128_si256(v, 1));
  s = _mm_add_epi32(s, _mm_shuffle_epi32(s, _MM_SHUFFLE(1, 0, 3, 2)));
  s = _mm_add_epi32(s, _mm_shuffle_epi32(s, _MM_SHUFFLE(2, 3, 0, 1)));
  return _mm_cvtsi128_si32(s);
}
inline __m256i ld(const std::int8_t* p) { return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)); }

// The fused kernel's product steps: u = x XOR 0x80 once per call, one VPDPBUSD per 32 products.
struct Dot {
  struct X {
    __m256i ux;
  };
  static __m256i second(__m256i xv) { return _mm256_xor_si256(xv, _mm256_set1_epi8(static_cast<char>(0x80))); }
  static X load(const std::int8_t*, const std::int8_t* as) { return X{ld(as)}; }
  static __m256i mac(__m256i acc, const X& x, __m256i w) { return _mm256_dpbusd_avx_epi32(acc, x.ux, w); }
  static X bcast4(const std::int8_t*, const std::int8_t* as) {
    std::int32_t ai;
    std::memcpy(&ai, as, 4);
    return X{_mm256_set1_epi32(ai)};
  }
};

#include "kernels/qnn/fc_x86_fused.inc"

}  // namespace

void gemv_acc_avxvnni(const std::int8_t* w, std::size_t rows, std::size_t stride, const std::int8_t* x,
                      const std::int32_t* bias, std::int32_t* acc) {
  const __m256i flip = _mm256_set1_epi8(static_cast<char>(0x80));
  std::size_t r = 0;
  for (; r + 4 <= rows; r += 4) {
    __m256i a0 = _mm256_setzero_si256(), a1 = a0, a2 = a0, a3 = a0;
    const std::int8_t* w0 = w + r * stride;
    for (std::size_t k = 0; k < stride; k += 32) {
      const __m256i ux = _mm256_xor_si256(ld(x + k), flip);
      a0 = _mm256_dpbusd_avx_epi32(a0, ux, ld(w0 + k));
      a1 = _mm256_dpbusd_avx_epi32(a1, ux, ld(w0 + stride + k));
      a2 = _mm256_dpbusd_avx_epi32(a2, ux, ld(w0 + 2 * stride + k));
      a3 = _mm256_dpbusd_avx_epi32(a3, ux, ld(w0 + 3 * stride + k));
    }
    const __m256i h = _mm256_hadd_epi32(_mm256_hadd_epi32(a0, a1), _mm256_hadd_epi32(a2, a3));
    const __m128i s = _mm_add_epi32(_mm256_castsi256_si128(h), _mm256_extracti128_si256(h, 1));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(bias + r));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(acc + r), _mm_add_epi32(s, b));
  }
  for (; r < rows; ++r) {
    __m256i a0 = _mm256_setzero_si256();
    const std::int8_t* w0 = w + r * stride;
    for (std::size_t k = 0; k < stride; k += 32) {
      a0 = _mm256_dpbusd_avx_epi32(a0, _mm256_xor_si256(ld(x + k), flip), ld(w0 + k));
    }
    acc[r] = bias[r] + hsum(a0);
  }
}

void fc_fused_avxvnni(const FusedFc& f, const std::int8_t* x, std::int8_t* y) { fc_fused(f, x, y); }
void fc_fused_avxvnni(const FusedFc& f, const std::int8_t* x, std::int16_t* y) { fc_fused(f, x, y); }
void fc_fused_avxvnni(const FusedFc& f, const std::int8_t* x, std::int32_t* y) { fc_fused(f, x, y); }

}  // namespace imitfilm::qnn::detail
