// The fused x86 fully connected kernel: GEMV + requantisation + narrowing + store in one pass per
// group of 8 output rows, with the input read straight from the caller's array. Included (inside an
// anonymous namespace, so every including TU has its own internal copy compiled with its own ISA
// flags and nothing crosses the ODR) by kernels_avx2.cpp (-mavx2) and kernels_avxvnni.cpp
// (-mavx2 -mavxvnni). The including file defines `struct Dot` first:
//   struct Dot {
//     static __m256i second(__m256i xv);   // the per-call input transform (|x|, or x XOR 0x80)
//     struct X { ... };                    // one 32-byte input block (x and/or second(x))
//     static X load(const std::int8_t* xs, const std::int8_t* as);
//     static X bcast4(const std::int8_t* xs, const std::int8_t* as);  // 4 input bytes to all lanes
//     static __m256i mac(__m256i acc, const X& x, __m256i w);   // acc += 4-byte dots, lane by lane
//   };
// Why this exists (kernels/qnn/README.md, "Fused x86 path"): at batch 1 the small layers (64->7,
// 96->5) were dominated by fixed costs: the input memcpy, two dispatches, an int32 round trip through
// memory, a scalar requantisation tail for < 8 outputs and a per-output narrowing loop.
//
// Exactness: the accumulators are the same exact int32 sums as gemv_acc_* (same products, same
// additions, only grouped differently; int32 addition is associative and nothing overflows, see
// fc.hpp); requant8 is fx::requantize step for step; the narrowing packs cannot saturate because the
// values are already clamped to the output type.

// Eight lanes of fx::requantize, written step for step after the scalar definition. kShl = false
// when every left shift of the layer is 0 (configure() knows): sat_shl is then the identity.
template <bool kShl>
inline __m256i requant8(__m256i x, __m256i m, __m256i l, __m256i rs, __m256i vlo, __m256i vhi, __m256i zp) {
  __m256i v = x;
  if (kShl) {
    const __m256i imax = _mm256_set1_epi32(fx::kInt32Max);
    const __m256i imin = _mm256_set1_epi32(fx::kInt32Min);
    const __m256i hi_lim = _mm256_srav_epi32(imax, l);
    const __m256i lo_lim = _mm256_srav_epi32(imin, l);
    v = _mm256_sllv_epi32(x, l);
    v = _mm256_blendv_epi8(v, imax, _mm256_cmpgt_epi32(x, hi_lim));
    v = _mm256_blendv_epi8(v, imin, _mm256_cmpgt_epi32(lo_lim, x));
  } else {
    (void)l;
  }
  // srdhm: ((int64)v * m + 2^30) >> 31, low 32 bits (m > 0, so the INT32_MIN^2 case cannot occur).
  const __m256i nudge = _mm256_set1_epi64x(static_cast<long long>(1) << 30);
  const __m256i even = _mm256_srli_epi64(_mm256_add_epi64(_mm256_mul_epi32(v, m), nudge), 31);
  const __m256i odd = _mm256_srli_epi64(
      _mm256_add_epi64(_mm256_mul_epi32(_mm256_srli_epi64(v, 32), _mm256_srli_epi64(m, 32)), nudge), 31);
  v = _mm256_blend_epi32(even, _mm256_slli_epi64(odd, 32), 0xAA);
  // rdbpot
  const __m256i one = _mm256_set1_epi32(1);
  const __m256i mask = _mm256_sub_epi32(_mm256_sllv_epi32(one, rs), one);
  const __m256i rem = _mm256_and_si256(v, mask);
  const __m256i thr = _mm256_sub_epi32(_mm256_srai_epi32(mask, 1), _mm256_srai_epi32(v, 31));
  v = _mm256_sub_epi32(_mm256_srav_epi32(v, rs), _mm256_cmpgt_epi32(rem, thr));
  // clamp, then zero point
  v = _mm256_min_epi32(_mm256_max_epi32(v, vlo), vhi);
  return _mm256_add_epi32(v, zp);
}

inline __m256i ld32(const void* p) { return _mm256_loadu_si256(static_cast<const __m256i*>(p)); }

// Lane r of the result = the full horizontal sum of a[r] (r < 8): three rounds of VPHADDD and one
// cross-lane add instead of eight separate reductions.
inline __m256i hsum8(const __m256i* a) {
  const __m256i h0 = _mm256_hadd_epi32(_mm256_hadd_epi32(a[0], a[1]), _mm256_hadd_epi32(a[2], a[3]));
  const __m256i h1 = _mm256_hadd_epi32(_mm256_hadd_epi32(a[4], a[5]), _mm256_hadd_epi32(a[6], a[7]));
  return _mm256_add_epi32(_mm256_permute2x128_si256(h0, h1, 0x20), _mm256_permute2x128_si256(h0, h1, 0x31));
}

// Full groups of 8 rows are stored interleaved (configure(), kernels/qnn/README.md "Data layout"):
// 32-byte chunk c of group g holds W[8g + j][4c .. 4c + 3] at bytes 4j .. 4j + 3. One Dot::mac on a
// chunk and the 4 input bytes x[4c .. 4c + 3] broadcast to all lanes (Dot::bcast4) leaves row j's
// 4-product sum in int32 lane j, so the accumulator already is the 8 row sums: no horizontal
// reduction, no per-row loads, and the |x| (or x XOR 0x80) the products need is computed once per
// call, in prepare_input.
// kGroups groups (32 rows for 4) are walked together so that each broadcast serves kGroups chunks:
// with one group at a time the two broadcast loads per chunk, not the multiplies, were the limit
// (three loads per 32 products; Zen 4 and Intel cores issue two 256-bit loads per cycle).
template <int kGroups>
inline void groups_interleaved(const std::int8_t* w, std::size_t stride, const std::int8_t* xs, const std::int8_t* as,
                               __m256i* acc) {
  const std::size_t group_bytes = 8 * stride;
  const std::size_t chunks = stride / 4;  // a multiple of 8 (stride is a multiple of 32)
  __m256i a[kGroups][2];
#pragma GCC unroll 4
  for (int g = 0; g < kGroups; ++g) a[g][0] = a[g][1] = _mm256_setzero_si256();
  for (std::size_t c = 0; c < chunks; c += 2) {  // bounded: chunks <= kMaxFcIn / 4
    const typename Dot::X x0 = Dot::bcast4(xs + 4 * c, as + 4 * c);
    const typename Dot::X x1 = Dot::bcast4(xs + 4 * c + 4, as + 4 * c + 4);
#pragma GCC unroll 4
    for (int g = 0; g < kGroups; ++g) {
      const std::int8_t* wg = w + static_cast<std::size_t>(g) * group_bytes + 32 * c;
      a[g][0] = Dot::mac(a[g][0], x0, ld32(wg));
      a[g][1] = Dot::mac(a[g][1], x1, ld32(wg + 32));
    }
  }
#pragma GCC unroll 4
  for (int g = 0; g < kGroups; ++g) acc[g] = _mm256_add_epi32(a[g][0], a[g][1]);
}

// The last out % 8 rows keep the row-major layout (an interleaved partial group would need rows
// that do not exist). kRows (1..7) rows starting at w, whole 32-byte blocks of the prepared input;
// lanes >= kRows of the result are 0. The row count is a template argument so the accumulators live
// in registers.
template <int kRows>
inline __m256i group_rows(const std::int8_t* w, std::size_t stride, const std::int8_t* xs, const std::int8_t* as) {
  __m256i a[8];
#pragma GCC unroll 8
  for (int r = 0; r < 8; ++r) a[r] = _mm256_setzero_si256();
  for (std::size_t b = 0; b < stride; b += 32) {  // bounded: stride / 32 <= 512 blocks
    const Dot::X xb = Dot::load(xs + b, as + b);
#pragma GCC unroll 8
    for (int r = 0; r < kRows; ++r) a[r] = Dot::mac(a[r], xb, ld32(w + static_cast<std::size_t>(r) * stride + b));
  }
  return hsum8(a);
}

// Lanes [0, n) set (n in 1..8): masked loads / stores of a last partial group touch only the
// layer's own `out` entries (VPMASKMOVD does not access, and cannot fault on, masked-off lanes).
inline __m256i lane_mask(std::size_t n) {
  return _mm256_cmpgt_epi32(_mm256_set1_epi32(static_cast<int>(n)), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
}
inline __m256i ld_n(const std::int32_t* p, std::size_t n, __m256i mask) {
  return n == 8 ? ld32(p) : _mm256_maskload_epi32(p, mask);
}

// Narrowing stores of n (1..8) requantised lanes, already inside the output type's range.
inline void store_n(std::int32_t* y, __m256i v, std::size_t n, __m256i mask) {
  if (n == 8) {
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(y), v);
  } else {
    _mm256_maskstore_epi32(y, mask, v);
  }
}
inline void store_n(std::int16_t* y, __m256i v, std::size_t n, __m256i) {
  __m128i s = _mm_packs_epi32(_mm256_castsi256_si128(v), _mm256_extracti128_si256(v, 1));
  if (n == 8) {
    _mm_storeu_si128(reinterpret_cast<__m128i*>(y), s);
    return;
  }
  // Exactly n values: 4, 2, 1 of them by the bits of n (the caller's array has no slack).
  if (n & 4u) {
    _mm_storel_epi64(reinterpret_cast<__m128i*>(y), s);
    s = _mm_srli_si128(s, 8);
    y += 4;
  }
  if (n & 2u) {
    const std::int32_t t = _mm_cvtsi128_si32(s);
    std::memcpy(y, &t, 4);
    s = _mm_srli_si128(s, 4);
    y += 2;
  }
  if (n & 1u) *y = static_cast<std::int16_t>(_mm_cvtsi128_si32(s));
}
inline void store_n(std::int8_t* y, __m256i v, std::size_t n, __m256i) {
  const __m128i s16 = _mm_packs_epi32(_mm256_castsi256_si128(v), _mm256_extracti128_si256(v, 1));
  std::uint64_t bits = static_cast<std::uint64_t>(_mm_cvtsi128_si64(_mm_packs_epi16(s16, s16)));
  if (n == 8) {
    std::memcpy(y, &bits, 8);
    return;
  }
  if (n & 4u) {
    const auto t = static_cast<std::uint32_t>(bits);
    std::memcpy(y, &t, 4);
    bits >>= 32;
    y += 4;
  }
  if (n & 2u) {
    const auto t = static_cast<std::uint16_t>(bits);
    std::memcpy(y, &t, 2);
    bits >>= 16;
    y += 2;
  }
  if (n & 1u) *y = static_cast<std::int8_t>(bits);
}

// Writes the input, zero-padded to `stride`, to f.scratch[0, stride) and Dot::second of it (|x| for
// AVX2, x XOR 0x80 for AVX-VNNI) to f.scratch[stride, 2 stride), without reading outside x[0, in).
// Whole 32-byte blocks are copied as they are; the last 1..31 bytes, for in >= 32, come from the 32
// bytes ending at x + in, moved down by 32 - in % 32 bytes with two in-lane shuffles whose masks
// configure() prepared (tail_a, tail_b; the lanes past the tail become 0). Shorter inputs are copied
// byte by byte into the scratch, zeroed at configure().
inline void prepare_input(const FusedFc& f, const std::int8_t* x) {
  std::int8_t* xs = f.scratch;
  std::int8_t* as = f.scratch + f.stride;
  const std::size_t full = f.in / 32;
  for (std::size_t b = 0; b < full; ++b) {  // bounded: in / 32 <= 512
    const __m256i v = ld32(x + 32 * b);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(xs + 32 * b), v);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(as + 32 * b), Dot::second(v));
  }
  if (f.in % 32 == 0) return;
  __m256i t;
  if (f.in >= 32) {
    const __m256i l = ld32(x + f.in - 32);
    const __m256i ls = _mm256_permute2x128_si256(l, l, 0x01);
    t = _mm256_or_si256(_mm256_shuffle_epi8(l, ld32(f.tail_a)), _mm256_shuffle_epi8(ls, ld32(f.tail_b)));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(xs + 32 * full), t);
  } else {
    for (std::size_t i = 0; i < f.in; ++i) xs[i] = x[i];  // bounded: in < 32
    t = ld32(xs);
  }
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(as + 32 * full), Dot::second(t));
}

template <bool kShl, typename Out>
inline void fc_fused_impl(const FusedFc& f, const std::int8_t* x, Out* y) {
  prepare_input(f, x);
  const std::int8_t* xs = f.scratch;
  const std::int8_t* as = f.scratch + f.stride;
  const __m256i vlo = _mm256_set1_epi32(f.q.lo - f.q.zero_point);
  const __m256i vhi = _mm256_set1_epi32(f.q.hi - f.q.zero_point);
  const __m256i zp = _mm256_set1_epi32(f.q.zero_point);
  const std::size_t rows = f.rows;
  const std::size_t stride = f.stride;
  // Requantises and stores n (1..8) rows' sums starting at row r.
  const auto finish = [&](std::size_t r, std::size_t n, __m256i acc) {
    const __m256i mask = lane_mask(n);
    acc = _mm256_add_epi32(acc, ld_n(f.bias + r, n, mask));
    const __m256i v = requant8<kShl>(acc, ld_n(f.q.multiplier + r, n, mask), ld_n(f.q.left_shift + r, n, mask),
                                     ld_n(f.q.right_shift + r, n, mask), vlo, vhi, zp);
    store_n(y + r, v, n, mask);
  };
  const std::size_t full_groups = rows / 8;
  std::size_t g = 0;
  __m256i acc[4];
  for (; g + 4 <= full_groups; g += 4) {  // bounded: rows / 32 passes
    groups_interleaved<4>(f.w + 8 * g * stride, stride, xs, as, acc);
#pragma GCC unroll 4
    for (int k = 0; k < 4; ++k) finish(8 * (g + static_cast<std::size_t>(k)), 8, acc[k]);
  }
  const std::size_t left_groups = full_groups - g;
  if (left_groups > 0) {
    const std::int8_t* w = f.w + 8 * g * stride;
    switch (left_groups) {
      case 1: groups_interleaved<1>(w, stride, xs, as, acc); break;
      case 2: groups_interleaved<2>(w, stride, xs, as, acc); break;
      default: groups_interleaved<3>(w, stride, xs, as, acc); break;
    }
    for (std::size_t k = 0; k < left_groups; ++k) finish(8 * (g + k), 8, acc[k]);  // bounded: <= 3
  }
  const std::size_t r = 8 * full_groups;
  const std::size_t n = rows - r;
  if (n == 0) return;
  const std::int8_t* w = f.w + r * stride;
  __m256i tail;
  switch (n) {
    case 1: tail = group_rows<1>(w, stride, xs, as); break;
    case 2: tail = group_rows<2>(w, stride, xs, as); break;
    case 3: tail = group_rows<3>(w, stride, xs, as); break;
    case 4: tail = group_rows<4>(w, stride, xs, as); break;
    case 5: tail = group_rows<5>(w, stride, xs, as); break;
    case 6: tail = group_rows<6>(w, stride, xs, as); break;
    default: tail = group_rows<7>(w, stride, xs, as); break;
  }
  finish(r, n, tail);
}

template <typename Out>
inline void fc_fused(const FusedFc& f, const std::int8_t* x, Out* y) {
  if (f.any_left_shift) {
    fc_fused_impl<true>(f, x, y);
  } else {
    fc_fused_impl<false>(f, x, y);
  }
}
