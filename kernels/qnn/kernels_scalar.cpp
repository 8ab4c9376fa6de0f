// The scalar reference: defines the result every other path must reproduce bit for bit.
#include "kernels/qnn/fixedpoint.hpp"
#include "kernels/qnn/kernels.hpp"

namespace imitfilm::qnn::detail {

void gemv_acc_scalar(const std::int8_t* w, std::size_t rows, std::size_t stride, const std::int8_t* x,
                     const std::int32_t* bias, std::int32_t* acc) {
  for (std::size_t r = 0; r < rows; ++r) {
    const std::int8_t* row = w + r * stride;
    std::int32_t sum = bias[r];
    for (std::size_t k = 0; k < stride; ++k) {
      sum += static_cast<std::int32_t>(row[k]) * static_cast<std::int32_t>(x[k]);
    }
    acc[r] = sum;
  }
}

void requant_scalar(const std::int32_t* acc, std::size_t n, const Requant& q, std::int32_t* out) {
  for (std::size_t r = 0; r < n; ++r) {
    out[r] = fx::requantize(acc[r], q.multiplier[r], q.left_shift[r], q.right_shift[r], q.zero_point,
                            q.lo, q.hi);
  }
}

void prepare_fused_tail(FusedFc& f) {
  // tail[j] = L[j + s] for j < 32 - s, L = the 32 bytes ending at x + in, s = 32 - in % 32.
  // Lane 0 takes byte t = j + s from L's low half (t < 16, via tail_a) or from its high half (via
  // the half-swapped copy, tail_b); lane 1 takes it from L's high half (in-lane index t - 16).
  const std::size_t rem = f.in % 32;
  const std::size_t s = 32 - rem;
  for (std::size_t j = 0; j < 32; ++j) {
    f.tail_a[j] = 0x80;
    f.tail_b[j] = 0x80;
    const std::size_t t = j + s;
    if (rem == 0 || t >= 32) continue;
    if (j < 16) {
      if (t < 16) {
        f.tail_a[j] = static_cast<std::uint8_t>(t);
      } else {
        f.tail_b[j] = static_cast<std::uint8_t>(t - 16);
      }
    } else {
      f.tail_a[j] = static_cast<std::uint8_t>(t - 16);
    }
  }
}

}  // namespace imitfilm::qnn::detail
