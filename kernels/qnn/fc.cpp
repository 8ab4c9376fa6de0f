#include "kernels/qnn/fc.hpp"

#include <cstring>

namespace imitfilm::qnn {

Status check_multiplier(std::int32_t multiplier, std::int32_t exponent) {
  if (multiplier < (1 << 30) || exponent < -31 || exponent > 15) return Status::kMultiplierOutOfRange;
  return Status::kOk;
}

Status FullyConnected::configure(const FcParams& p, const FcMemory& mem, Path path) {
  configured_ = false;
  if (p.in == 0 || p.out == 0) return Status::kZeroSize;
  if (mem.weights == nullptr || mem.input == nullptr || mem.bias == nullptr || mem.multiplier == nullptr ||
      mem.left_shift == nullptr || mem.right_shift == nullptr || mem.acc == nullptr || mem.out32 == nullptr) {
    return Status::kNullPointer;
  }
  if (p.in > mem.max_in || p.out > mem.max_out) return Status::kOverCapacity;
  if (p.in > kMaxFcIn) return Status::kAccumulatorOverflow;
  if (p.weights == nullptr || p.multiplier == nullptr || p.exponent == nullptr) return Status::kNullPointer;
  if (p.input_zero_point < -128 || p.input_zero_point > 127) return Status::kZeroPointOutOfRange;
  if (p.output_type == OutputType::kInt8) {
    if (p.output_zero_point < -128 || p.output_zero_point > 127) return Status::kZeroPointOutOfRange;
  } else if (p.output_zero_point != 0) {
    return Status::kZeroPointOutOfRange;
  }
  if (!path_available(path)) return Status::kPathUnavailable;
  const std::size_t stride = padded_cols(p.in);
  if (path == Path::kCuda) {
    const detail::CudaBackend* cuda = detail::cuda_backend();
    if (cuda == nullptr || p.out * stride > cuda->max_weight_bytes || p.out > cuda->max_rows) {
      return Status::kPathUnavailable;
    }
  }
  for (std::size_t o = 0; o < p.out; ++o) {
    if (check_multiplier(p.multiplier[o], p.exponent[o]) != Status::kOk) return Status::kMultiplierOutOfRange;
    if (p.bias != nullptr && (p.bias[o] > kMaxAbsBias || p.bias[o] < -kMaxAbsBias)) {
      return Status::kBiasOutOfRange;
    }
    for (std::size_t i = 0; i < p.in; ++i) {
      if (p.weights[o * p.in + i] == -128) return Status::kWeightOutOfRange;
    }
  }

  // All checks passed: now write the buffers. The fused x86 paths store every full group of 8 rows
  // interleaved (fc_x86_fused.inc): byte (o, i) of group g = o / 8 goes to
  // g * 8 * stride + (i / 4) * 32 + (o % 8) * 4 + i % 4; the last out % 8 rows stay row-major. The
  // group occupies the same bytes as its 8 row-major rows, so the buffer size is unchanged.
  const bool interleave = path == Path::kAvx2 || path == Path::kAvxVnni;
  const std::size_t interleaved_rows = interleave ? p.out / 8 * 8 : 0;
  for (std::size_t o = 0; o < p.out; ++o) {
    std::int32_t row_sum = 0;
    for (std::size_t i = 0; i < stride; ++i) {
      const std::int8_t v = i < p.in ? p.weights[o * p.in + i] : std::int8_t{0};
      const std::size_t at = o < interleaved_rows
                                 ? o / 8 * 8 * stride + i / 4 * 32 + o % 8 * 4 + i % 4
                                 : o * stride + i;
      mem.weights[at] = v;
      row_sum += v;
    }
    const std::int32_t b = p.bias != nullptr ? p.bias[o] : 0;
    // The AVX-VNNI kernel sums W * (x + 128) (kernels_avxvnni.cpp): its bias carries the extra -128 * rowsum.
    const std::int32_t zx = path == Path::kAvxVnni ? p.input_zero_point + 128 : p.input_zero_point;
    mem.bias[o] = b - zx * row_sum;
    mem.multiplier[o] = p.multiplier[o];
    mem.left_shift[o] = p.exponent[o] > 0 ? p.exponent[o] : 0;
    mem.right_shift[o] = p.exponent[o] < 0 ? -p.exponent[o] : 0;
  }
  std::memset(mem.input, 0, 2 * stride);  // x copy, then |x| (or x XOR 0x80) for the fused paths

  const bool is8 = p.output_type == OutputType::kInt8;
  const std::int32_t type_lo = is8 ? -128 : -32768;
  const std::int32_t type_hi = is8 ? 127 : 32767;
  rq_ = detail::Requant{mem.multiplier, mem.left_shift, mem.right_shift, p.output_zero_point,
                        p.relu ? p.output_zero_point : type_lo, type_hi};
  fused8_ = nullptr;
  fused16_ = nullptr;
  fused32_ = nullptr;
#if defined(IMITFILM_QNN_X86)
  if (path == Path::kAvx2) {
    fused8_ = detail::fc_fused_avx2;
    fused16_ = detail::fc_fused_avx2;
    fused32_ = detail::fc_fused_avx2;
  }
#endif
#if defined(IMITFILM_QNN_AVXVNNI)
  if (path == Path::kAvxVnni) {
    fused8_ = detail::fc_fused_avxvnni;
    fused16_ = detail::fc_fused_avxvnni;
    fused32_ = detail::fc_fused_avxvnni;
  }
#endif
  bool any_left_shift = false;
  for (std::size_t o = 0; o < p.out; ++o) any_left_shift = any_left_shift || mem.left_shift[o] != 0;
  fused_.w = mem.weights;
  fused_.bias = mem.bias;
  fused_.q = rq_;
  fused_.scratch = mem.input;  // zeroed above; 2 * padded_cols(max_in) bytes
  fused_.rows = p.out;
  fused_.stride = stride;
  fused_.in = p.in;
  fused_.any_left_shift = any_left_shift;
  detail::prepare_fused_tail(fused_);

  mem_ = mem;
  in_ = p.in;
  out_ = p.out;
  stride_ = stride;
  path_ = path;
  type_ = p.output_type;
  configured_ = true;
  return Status::kOk;
}

void FullyConnected::compute(const std::int8_t* x) {
  std::memcpy(mem_.input, x, in_);
  if (path_ == Path::kCuda) {
    // Registered backends report device failures; the layer has no run-time error channel for
    // them beyond leaving out32 at its previous value (documented in README, known limits).
    (void)detail::cuda_backend()->fc(mem_.weights, out_, stride_, mem_.input, mem_.bias, rq_, mem_.out32);
    return;
  }
  detail::gemv_acc(path_, mem_.weights, out_, stride_, mem_.input, mem_.bias, mem_.acc);
  detail::requant(path_, mem_.acc, out_, rq_, mem_.out32);
}

Status FullyConnected::run_raw(const std::int8_t* x, const std::int32_t*& out32) {
  if (!configured_) return Status::kNotConfigured;
  if (fused32_ != nullptr) {
    fused32_(fused_, x, mem_.out32);
  } else {
    compute(x);
  }
  out32 = mem_.out32;
  return Status::kOk;
}

Status FullyConnected::run(const std::int8_t* x, std::int8_t* y) {
  if (!configured_) return Status::kNotConfigured;
  if (type_ != OutputType::kInt8) return Status::kActivationRange;
  if (fused8_ != nullptr) {
    fused8_(fused_, x, y);
    return Status::kOk;
  }
  compute(x);
  for (std::size_t o = 0; o < out_; ++o) y[o] = static_cast<std::int8_t>(mem_.out32[o]);
  return Status::kOk;
}

Status FullyConnected::run(const std::int8_t* x, std::int16_t* y) {
  if (!configured_) return Status::kNotConfigured;
  if (type_ != OutputType::kInt16) return Status::kActivationRange;
  if (fused16_ != nullptr) {
    fused16_(fused_, x, y);
    return Status::kOk;
  }
  compute(x);
  for (std::size_t o = 0; o < out_; ++o) y[o] = static_cast<std::int16_t>(mem_.out32[o]);
  return Status::kOk;
}

}  // namespace imitfilm::qnn
