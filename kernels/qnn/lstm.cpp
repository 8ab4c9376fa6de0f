#include "kernels/qnn/lstm.hpp"

#include "kernels/qnn/elementwise.hpp"
#include "kernels/qnn/fixedpoint.hpp"
#include "kernels/qnn/kernels.hpp"
#include "kernels/qnn/lut.hpp"

namespace imitfilm::qnn {

Status Lstm::configure(const LstmParams& p, const LstmMemory& mem, Path path) {
  configured_ = false;
  if (p.in == 0 || p.hidden == 0) return Status::kZeroSize;
  if (mem.h == nullptr || mem.c == nullptr || mem.pre == nullptr) return Status::kNullPointer;
  if (p.in > mem.max_in || p.hidden > mem.max_hidden) return Status::kOverCapacity;
  if (p.cell_shift < 0 || p.cell_shift > 15) return Status::kCellShiftOutOfRange;
  if (p.hidden_zero_point < -128 || p.hidden_zero_point > 127) return Status::kZeroPointOutOfRange;
  if (check_multiplier(p.hidden_multiplier, p.hidden_exponent) != Status::kOk) {
    return Status::kMultiplierOutOfRange;
  }
  FcParams x;
  x.in = p.in;
  x.out = 4 * p.hidden;
  x.weights = p.input_weights;
  x.bias = p.bias;
  x.multiplier = p.input_multiplier;
  x.exponent = p.input_exponent;
  x.input_zero_point = p.input_zero_point;
  x.output_type = OutputType::kInt16;
  Status s = fcx_.configure(x, mem.input_fc, path);
  if (s != Status::kOk) return s;
  FcParams h;
  h.in = p.hidden;
  h.out = 4 * p.hidden;
  h.weights = p.recurrent_weights;
  h.multiplier = p.recurrent_multiplier;
  h.exponent = p.recurrent_exponent;
  h.input_zero_point = p.hidden_zero_point;
  h.output_type = OutputType::kInt16;
  s = fch_.configure(h, mem.recurrent_fc, path);
  if (s != Status::kOk) return s;
  mem_ = mem;
  in_ = p.in;
  hidden_ = p.hidden;
  cell_shift_ = p.cell_shift;
  h_zp_ = p.hidden_zero_point;
  h_mult_ = p.hidden_multiplier;
  h_left_ = p.hidden_exponent > 0 ? p.hidden_exponent : 0;
  h_right_ = p.hidden_exponent < 0 ? -p.hidden_exponent : 0;
  // The AVX2 pointwise stage serves both AVX2 paths (AVX-VNNI implies AVX2).
  pointwise_avx2_ = path == Path::kAvx2 || path == Path::kAvxVnni;
  configured_ = true;
  reset();
  return Status::kOk;
}

void Lstm::reset() {
  for (std::size_t u = 0; u < hidden_; ++u) {
    mem_.h[u] = static_cast<std::int8_t>(h_zp_);
    mem_.c[u] = 0;
  }
}

Status Lstm::step(const std::int8_t* x) {
  if (!configured_) return Status::kNotConfigured;
  const std::int32_t* gx = nullptr;
  const std::int32_t* gh = nullptr;
  (void)fcx_.run_raw(x, gx);
  (void)fch_.run_raw(mem_.h, gh);  // reads h into its own padded copy before h is overwritten
  std::size_t done = 0;  // units already updated by a SIMD pointwise stage
#if defined(IMITFILM_QNN_X86)
  if (pointwise_avx2_) {
    const detail::LstmPointwise pw{kSigmoidTableQ15, kTanhTableQ15, hidden_, cell_shift_, h_mult_, h_left_,
                                   h_right_, h_zp_};
    done = detail::lstm_pointwise_avx2(pw, gx, gh, mem_.c, mem_.h);
    if (done == hidden_) return Status::kOk;
  }
#endif
  const std::size_t rows = 4 * hidden_;
  for (std::size_t r = 0; r < rows; ++r) {
    mem_.pre[r] = fx::add_sat16(static_cast<std::int16_t>(gx[r]), static_cast<std::int16_t>(gh[r]));
  }
  // Everything the unit loop needs is copied into locals first: the int8 stores to h may alias any
  // object, so members read through `this` would otherwise be reloaded on every iteration.
  const std::size_t hidden = hidden_;
  const std::int16_t* pi = mem_.pre;
  const std::int16_t* pf = pi + hidden;
  const std::int16_t* pg = pi + 2 * hidden;
  const std::int16_t* po = pi + 3 * hidden;
  std::int16_t* c = mem_.c;
  std::int8_t* h = mem_.h;
  const int k = cell_shift_;
  const std::int32_t mult = h_mult_;
  const int left = h_left_;
  const int right = h_right_;
  const std::int32_t zp = h_zp_;
  for (std::size_t u = done; u < hidden; ++u) {
    std::int16_t cu = c[u];
    const std::int32_t h_q30 = lstm_unit(pi[u], pf[u], pg[u], po[u], k, cu);
    c[u] = cu;
    h[u] = static_cast<std::int8_t>(fx::requantize(h_q30, mult, left, right, zp, -128, 127));
  }
  return Status::kOk;
}

Status Lstm::run_sequence(const std::int8_t* xs, std::size_t steps, std::size_t x_stride, std::int8_t* hs) {
  if (!configured_) return Status::kNotConfigured;
  for (std::size_t t = 0; t < steps; ++t) {
    (void)step(xs + t * x_stride);
    if (hs != nullptr) {
      for (std::size_t u = 0; u < hidden_; ++u) hs[t * hidden_ + u] = mem_.h[u];
    }
  }
  return Status::kOk;
}

}  // namespace imitfilm::qnn
