// x86 AVX2 GEMV and requantisation (compiled with -mavx2 for this file only; called only when
// __builtin_cpu_supports("avx2")).
//
// Why the products are exact: VPMADDUBSW multiplies unsigned by signed bytes and adds pairs into a
// *saturating* int16. We feed it |x| (in [0, 128], unsigned) and sign(w, x) (w with x's sign; safe to
// negate because w is in [-127, 127]); each pair is then at most 2 * 128 * 127 = 32512 < 32767, so the
// saturation never triggers and VPMADDWD by 1 widens the pairs to int32 exactly. With w = -128 and
// x < 0 the negation wraps (-(-128) = -128 in int8) and the product has the wrong sign.
#include <immintrin.h>

#include <cstring>

#include "kernels/qnn/fixedpoint.hpp"
#include "kernels/qnn/kernels.hpp"

namespace imitfilm::qnn::detail {

namespace {

inline __m256i dot32(__m256i ax, __m256i xv, const std::int8_t* wp, __m256i ones) {
  const __m256i wv = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(wp));
  return _mm256_madd_epi16(_mm256_maddubs_epi16(ax, _mm256_sign_epi8(wv, xv)), ones);
}

inline std::int32_t hsum(__m256i v) {
  __m128i s = _mm_add_epi32(_mm256_castsi256_si128(v), _mm256_extracti128_si256(v, 1));
  s = _mm_add_epi32(s, _mm_shuffle_epi32(s, _MM_SHUFFLE(1, 0, 3, 2)));
  s = _mm_add_epi32(s, _mm_shuffle_epi32(s, _MM_SHUFFLE(2, 3, 0, 1)));
  return _mm_cvtsi128_si32(s);
}

// The fused kernel's product steps: the same sign trick as dot32, with |x| computed once per call.
struct Dot {
  struct X {
    __m256i ax;
    __m256i xv;
  };
  static __m256i second(__m256i xv) { return _mm256_abs_epi8(xv); }
  static X load(const std::int8_t* xs, const std::int8_t* as) {
    return X{_mm256_loadu_si256(reinterpret_cast<const __m256i*>(as)),
             _mm256_loadu_si256(reinterpret_cast<const __m256i*>(xs))};
  }
  static __m256i mac(__m256i acc, const X& x, __m256i w) {
    const __m256i p = _mm256_maddubs_epi16(x.ax, _mm256_sign_epi8(w, x.xv));
    return _mm256_add_epi32(acc, _mm256_madd_epi16(p, _mm256_set1_epi16(1)));
  }
  static X bcast4(const std::int8_t* xs, const std::int8_t* as) {
    std::int32_t xi;
    std::int32_t ai;
    std::memcpy(&xi, xs, 4);
    std::memcpy(&ai, as, 4);
    return X{_mm256_set1_epi32(ai), _mm256_set1_epi32(xi)};
  }
};

#include "kernels/qnn/fc_x86_fused.inc"

}  // namespace

void gemv_acc_avx2(const std::int8_t* w, std::size_t rows, std::size_t stride, const std::int8_t* x,
                   const std::int32_t* bias, std::int32_t* acc) {
  const __m256i ones = _mm256_set1_epi16(1);
  std::size_t r = 0;
  for (; r + 4 <= rows; r += 4) {
    __m256i a0 = _mm256_setzero_si256(), a1 = a0, a2 = a0, a3 = a0;
    const std::int8_t* w0 = w + r * stride;
    for (std::size_t k = 0; k < stride; k += 32) {
      const __m256i xv = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(x + k));
      const __m256i ax = _mm256_abs_epi8(xv);
      a0 = _mm256_add_epi32(a0, dot32(ax, xv, w0 + k, ones));
      a1 = _mm256_add_epi32(a1, dot32(ax, xv, w0 + stride + k, ones));
      a2 = _mm256_add_epi32(a2, dot32(ax, xv, w0 + 2 * stride + k, ones));
      a3 = _mm256_add_epi32(a3, dot32(ax, xv, w0 + 3 * stride + k, ones));
    }
    // Four horizontal sums at once: [a0 a1 a2 a3] per 128-bit half, then the halves added.
    const __m256i h01 = _mm256_hadd_epi32(a0, a1);
    const __m256i h23 = _mm256_hadd_epi32(a2, a3);
    const __m256i h = _mm256_hadd_epi32(h01, h23);
    const __m128i s = _mm_add_epi32(_mm256_castsi256_si128(h), _mm256_extracti128_si256(h, 1));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(bias + r));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(acc + r), _mm_add_epi32(s, b));
  }
  for (; r < rows; ++r) {
    __m256i a0 = _mm256_setzero_si256();
    const std::int8_t* w0 = w + r * stride;
    for (std::size_t k = 0; k < stride; k += 32) {
      const __m256i xv = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(x + k));
      a0 = _mm256_add_epi32(a0, dot32(_mm256_abs_epi8(xv), xv, w0 + k, ones));
    }
    acc[r] = bias[r] + hsum(a0);
  }
}


void requant_avx2(const std::int32_t* acc, std::size_t n, const Requant& q, std::int32_t* out) {
  const __m256i vlo = _mm256_set1_epi32(q.lo - q.zero_point);
  const __m256i vhi = _mm256_set1_epi32(q.hi - q.zero_point);
  const __m256i zp = _mm256_set1_epi32(q.zero_point);
  std::size_t r = 0;
  for (; r + 8 <= n; r += 8) {
    const auto ld = [r](const std::int32_t* p) {
      return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + r));
    };
    const __m256i v = requant8<true>(ld(acc), ld(q.multiplier), ld(q.left_shift), ld(q.right_shift), vlo, vhi, zp);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + r), v);
  }
  for (; r < n; ++r) {
    out[r] = fx::requantize(acc[r], q.multiplier[r], q.left_shift[r], q.right_shift[r], q.zero_point,
                            q.lo, q.hi);
  }
}

namespace {

// T[i] | T[i + 1] << 16 for 8 indices i <= 511 (little-endian: one 32-bit load at T + i, inside the
// 513 entries). Eight scalar loads and inserts rather than VPGATHERDD: on the EPYC (Zen 4) build
// machine the gather measured 3.5 ns per 8 lanes, this 2.2 ns.
inline __m256i table_pairs(const std::int16_t* table, __m256i i) {
  const auto ld = [table](std::uint64_t k) {
    std::int32_t v;
    std::memcpy(&v, table + static_cast<std::uint32_t>(k), 4);
    return v;
  };
  const __m128i il = _mm256_castsi256_si128(i);
  const __m128i ih = _mm256_extracti128_si256(i, 1);
  const auto a = static_cast<std::uint64_t>(_mm_cvtsi128_si64(il));
  const auto b = static_cast<std::uint64_t>(_mm_extract_epi64(il, 1));
  const auto c = static_cast<std::uint64_t>(_mm_cvtsi128_si64(ih));
  const auto d = static_cast<std::uint64_t>(_mm_extract_epi64(ih, 1));
  __m128i lo = _mm_cvtsi32_si128(ld(a));
  lo = _mm_insert_epi32(lo, ld(a >> 32), 1);
  lo = _mm_insert_epi32(lo, ld(b), 2);
  lo = _mm_insert_epi32(lo, ld(b >> 32), 3);
  __m128i hi = _mm_cvtsi32_si128(ld(c));
  hi = _mm_insert_epi32(hi, ld(c >> 32), 1);
  hi = _mm_insert_epi32(hi, ld(d), 2);
  hi = _mm_insert_epi32(hi, ld(d >> 32), 3);
  return _mm256_inserti128_si256(_mm256_castsi128_si256(lo), hi, 1);
}

// fx::lut513 on 8 int32 lanes holding Q3.12 values; the interpolation is the scalar expression in
// int32, where it cannot overflow.
inline __m256i lut513_8(const std::int16_t* table, __m256i x) {
  const __m256i u = _mm256_add_epi32(x, _mm256_set1_epi32(32768));
  const __m256i i = _mm256_srli_epi32(u, 7);
  const __m256i f = _mm256_and_si256(u, _mm256_set1_epi32(127));
  const __m256i d = table_pairs(table, i);
  const __m256i a = _mm256_srai_epi32(_mm256_slli_epi32(d, 16), 16);
  const __m256i b = _mm256_srai_epi32(d, 16);
  const __m256i t = _mm256_mullo_epi32(_mm256_sub_epi32(b, a), f);
  return _mm256_add_epi32(a, _mm256_srai_epi32(_mm256_add_epi32(t, _mm256_set1_epi32(64)), 7));
}

inline __m256i sat16_8(__m256i v) {
  return _mm256_min_epi32(_mm256_max_epi32(v, _mm256_set1_epi32(-32768)), _mm256_set1_epi32(32767));
}

// fx::rdbpot with one exponent e in [0, 31] for all lanes.
inline __m256i rdbpot_8(__m256i v, int e) {
  const __m256i mask = _mm256_set1_epi32(static_cast<int>((1u << static_cast<unsigned>(e)) - 1u));
  const __m256i rem = _mm256_and_si256(v, mask);
  const __m256i thr = _mm256_sub_epi32(_mm256_srai_epi32(mask, 1), _mm256_srai_epi32(v, 31));
  return _mm256_sub_epi32(_mm256_sra_epi32(v, _mm_cvtsi32_si128(e)), _mm256_cmpgt_epi32(rem, thr));
}

}  // namespace

std::size_t lstm_pointwise_avx2(const LstmPointwise& p, const std::int32_t* gx, const std::int32_t* gh,
                                std::int16_t* c, std::int8_t* h) {
  const std::size_t hidden = p.hidden;
  const int k = p.cell_shift;
  const __m256i m = _mm256_set1_epi32(p.h_multiplier);
  const __m256i l = _mm256_set1_epi32(p.h_left);
  const __m256i rs = _mm256_set1_epi32(p.h_right);
  const __m256i vlo = _mm256_set1_epi32(-128 - p.h_zero_point);
  const __m256i vhi = _mm256_set1_epi32(127 - p.h_zero_point);
  const __m256i zp = _mm256_set1_epi32(p.h_zero_point);
  const auto pre = [gx, gh](std::size_t r) {  // sat16(FCx + FCh): both already inside int16
    return sat16_8(_mm256_add_epi32(ld32(gx + r), ld32(gh + r)));
  };
  std::size_t u = 0;
  for (; u + 8 <= hidden; u += 8) {  // bounded: hidden / 8 groups
    const __m256i ig = lut513_8(p.sigmoid, pre(u));
    const __m256i fg = lut513_8(p.sigmoid, pre(hidden + u));
    const __m256i gg = lut513_8(p.tanh, pre(2 * hidden + u));
    const __m256i og = lut513_8(p.sigmoid, pre(3 * hidden + u));
    const __m256i c0 = _mm256_cvtepi16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(c + u)));
    // c = sat16(sat16(rdbpot(f * c, 15)) + sat16(rdbpot(i * g, 30 - k))); both products fit int32.
    const __m256i fc = sat16_8(rdbpot_8(_mm256_mullo_epi32(fg, c0), 15));
    const __m256i ic = sat16_8(rdbpot_8(_mm256_mullo_epi32(ig, gg), 30 - k));
    const __m256i c1 = sat16_8(_mm256_add_epi32(fc, ic));
    // cell_to_q3_12: rounding shift down for k >= 12, saturating shift up (c * 2^(12 - k) fits int32).
    const __m256i q = k >= 12 ? sat16_8(rdbpot_8(c1, k - 12))
                              : sat16_8(_mm256_sll_epi32(c1, _mm_cvtsi32_si128(12 - k)));
    const __m256i hq30 = _mm256_mullo_epi32(og, lut513_8(p.tanh, q));
    const __m256i hv = requant8<true>(hq30, m, l, rs, vlo, vhi, zp);
    // Narrow: both are inside their types already, so the saturating packs are exact.
    const __m128i c16 = _mm_packs_epi32(_mm256_castsi256_si128(c1), _mm256_extracti128_si256(c1, 1));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(c + u), c16);
    const __m128i h16 = _mm_packs_epi32(_mm256_castsi256_si128(hv), _mm256_extracti128_si256(hv, 1));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(h + u), _mm_packs_epi16(h16, h16));
  }
  return u;
}

void fc_fused_avx2(const FusedFc& f, const std::int8_t* x, std::int8_t* y) { fc_fused(f, x, y); }
void fc_fused_avx2(const FusedFc& f, const std::int8_t* x, std::int16_t* y) { fc_fused(f, x, y); }
void fc_fused_avx2(const FusedFc& f, const std::int8_t* x, std::int32_t* y) { fc_fused(f, x, y); }

}  // namespace imitfilm::qnn::detail
