// QNN-002..QNN-006: the fully connected layer. Every available path bit-identical to the scalar
// reference on random shapes 1..300 with extreme values; the scalar result checked against an
// independent int64 model; -128 weights refused and shown to break the SIMD pair accumulation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "kernels/qnn/fc.hpp"
#include "kernels/qnn/fixedpoint.hpp"
#include "kernels/qnn/kernels.hpp"
#include "tests/qnn/qnn_test_util.hpp"

namespace qnn = imitfilm::qnn;
using qnn::test::FcProblem;

namespace {

qnn::FcBuffers<300, 300> g_ref_buf;
qnn::FcBuffers<300, 300> g_path_buf;

// Independent model of QNN-002: exact int64 accumulation of w * (x - zx), then fixedpoint.hpp.
std::vector<std::int32_t> model(const FcProblem& pr, const qnn::FcParams& p) {
  std::vector<std::int32_t> y(pr.out);
  const bool is8 = p.output_type == qnn::OutputType::kInt8;
  for (std::size_t o = 0; o < pr.out; ++o) {
    std::int64_t acc = pr.bias[o];
    for (std::size_t i = 0; i < pr.in; ++i) {
      acc += static_cast<std::int64_t>(pr.w[o * pr.in + i]) * (pr.x[i] - p.input_zero_point);
    }
    EXPECT_LT(std::llabs(acc), std::int64_t{1} << 31);
    const int e = pr.expo[o];
    const std::int32_t lo = p.relu ? p.output_zero_point : (is8 ? -128 : -32768);
    y[o] = qnn::fx::requantize(static_cast<std::int32_t>(acc), pr.mult[o], e > 0 ? e : 0, e < 0 ? -e : 0,
                               p.output_zero_point, lo, is8 ? 127 : 32767);
  }
  return y;
}

template <typename T>
std::vector<std::int32_t> run_fc(qnn::FcBuffers<300, 300>& buf, const qnn::FcParams& p, qnn::Path path,
                                 const std::vector<std::int8_t>& x) {
  qnn::FullyConnected fc;
  EXPECT_EQ(fc.configure(p, buf.memory(), path), qnn::Status::kOk) << qnn::path_name(path);
  std::vector<T> y(p.out, 0);
  EXPECT_EQ(fc.run(x.data(), y.data()), qnn::Status::kOk);
  return std::vector<std::int32_t>(y.begin(), y.end());
}

}  // namespace

TEST(QnnFc, AllPathsBitIdenticalOnRandomShapes) {
  std::mt19937 rng(20);
  int saturated = 0;
  int total = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const std::size_t in = static_cast<std::size_t>(qnn::test::rand_int_ext(rng, 1, 300));
    const std::size_t out = static_cast<std::size_t>(qnn::test::rand_int_ext(rng, 1, 300));
    // Alternate exponent ranges: mostly in range, or heavily saturating (incl. left shifts).
    const bool wide = trial % 4 == 3;
    FcProblem pr = qnn::test::random_problem(rng, in, out, wide ? -31 : -14, wide ? 15 : -6);
    qnn::FcParams p = pr.params();
    p.input_zero_point = qnn::test::rand_int_ext(rng, -128, 127);
    p.output_type = trial % 3 == 2 ? qnn::OutputType::kInt16 : qnn::OutputType::kInt8;
    p.output_zero_point = p.output_type == qnn::OutputType::kInt8 ? qnn::test::rand_int_ext(rng, -128, 127) : 0;
    p.relu = trial % 5 == 1;
    const std::vector<std::int32_t> want = model(pr, p);
    const bool is8 = p.output_type == qnn::OutputType::kInt8;
    for (std::int32_t v : want) {
      saturated += (v == (is8 ? 127 : 32767) || v == (is8 ? -128 : -32768)) ? 1 : 0;
      ++total;
    }
    for (qnn::Path path : qnn::test::paths()) {
      const auto got = is8 ? run_fc<std::int8_t>(g_path_buf, p, path, pr.x)
                           : run_fc<std::int16_t>(g_path_buf, p, path, pr.x);
      ASSERT_EQ(got, want) << "path " << qnn::path_name(path) << " trial " << trial << " in " << in
                           << " out " << out;
    }
  }
  // The property test must exercise saturation, and not only saturation.
  EXPECT_GT(saturated, total / 50);
  EXPECT_LT(saturated, total / 2);
}

TEST(QnnFc, ExtremeInputsSaturateIdentically) {
  // All weights +-127, all inputs at one end, the zero point at the other: the largest accumulators.
  for (int sign = -1; sign <= 1; sign += 2) {
    FcProblem pr;
    pr.in = 300;
    pr.out = 17;
    pr.w.assign(pr.in * pr.out, static_cast<std::int8_t>(127 * sign));
    pr.x.assign(pr.in, -128);
    pr.bias.assign(pr.out, -sign * (1 << 30));
    pr.mult.assign(pr.out, 2147483647);
    pr.expo.assign(pr.out, 15);
    qnn::FcParams p = pr.params();
    p.input_zero_point = 127;
    const std::vector<std::int32_t> want = model(pr, p);
    for (std::int32_t v : want) EXPECT_EQ(v, sign > 0 ? -128 : 127);
    for (qnn::Path path : qnn::test::paths()) {
      EXPECT_EQ(run_fc<std::int8_t>(g_path_buf, p, path, pr.x), want) << qnn::path_name(path);
    }
  }
}

TEST(QnnFc, PaddedLayoutAndFoldedBias) {
  // QNN-003: rows padded to 32 bytes with zeros; bias' = bias - zx * row sum.
  std::mt19937 rng(21);
  FcProblem pr = qnn::test::random_problem(rng, 45, 3, -10, -8);
  qnn::FcParams p = pr.params();
  p.input_zero_point = -7;
  qnn::FullyConnected fc;
  ASSERT_EQ(fc.configure(p, g_ref_buf.memory(), qnn::Path::kScalar), qnn::Status::kOk);
  EXPECT_EQ(fc.stride(), 64u);
  for (std::size_t o = 0; o < 3; ++o) {
    std::int32_t sum = 0;
    for (std::size_t i = 0; i < 45; ++i) {
      EXPECT_EQ(fc.padded_weights()[o * 64 + i], pr.w[o * 45 + i]);
      sum += pr.w[o * 45 + i];
    }
    for (std::size_t i = 45; i < 64; ++i) EXPECT_EQ(fc.padded_weights()[o * 64 + i], 0);
    EXPECT_EQ(fc.folded_bias()[o], pr.bias[o] + 7 * sum);
  }
}

TEST(QnnFc, Minus128BreaksThePairAccumulation) {
  // Why weights stop at -127 (QNN-004). Two int8 products share one int16 lane on NEON
  // (VMULL + VMLAL) and in x86's VPMADDUBSW; at -128 * -128 the pair is 32768, one past int16.
  const std::int32_t pair = (-128 * -128) * 2;
  EXPECT_EQ(pair, 32768);
  EXPECT_EQ(static_cast<std::int16_t>(static_cast<std::uint16_t>(pair)), -32768);  // what the lane holds
  EXPECT_LE(127 * 128 * 2, 32767);  // the worst case with weights in [-127, 127]

  // On the SIMD path of this machine the raw kernel really gives a wrong sum with -128 weights.
  std::vector<std::int8_t> w(32, -128);
  std::vector<std::int8_t> x(32, -128);
  std::int32_t bias = 0;
  std::int32_t want = 0;
  qnn::detail::gemv_acc_scalar(w.data(), 1, 32, x.data(), &bias, &want);
  EXPECT_EQ(want, 32 * 16384);
  bool any_simd = false;
  for (qnn::Path path : qnn::test::paths()) {
    // AVX-VNNI has no int16 pair stage (and a different raw-kernel bias convention): not affected.
    if (path == qnn::Path::kScalar || path == qnn::Path::kCuda || path == qnn::Path::kAvxVnni) continue;
    any_simd = true;
    std::int32_t got = 0;
    qnn::detail::gemv_acc(path, w.data(), 1, 32, x.data(), &bias, &got);
    EXPECT_NE(got, want) << qnn::path_name(path) << " would have been exact: the -128 rule is not needed?";
    // And with -127 the same kernel is exact.
    std::vector<std::int8_t> w127(32, -127);
    qnn::detail::gemv_acc(path, w127.data(), 1, 32, x.data(), &bias, &got);
    EXPECT_EQ(got, 32 * 127 * 128) << qnn::path_name(path);
  }
  if (!any_simd) GTEST_SKIP() << "no SIMD path on this machine";

  // And the layer refuses such weights at configure().
  FcProblem pr;
  std::mt19937 rng(22);
  pr = qnn::test::random_problem(rng, 10, 4, -10, -8);
  pr.w[17] = -128;
  qnn::FullyConnected fc;
  EXPECT_EQ(fc.configure(pr.params(), g_ref_buf.memory()), qnn::Status::kWeightOutOfRange);
}

TEST(QnnFc, BadConfigurationsAreRefusedAtConfigure) {
  // QNN-006: every check happens in configure(), with a status that names the problem.
  std::mt19937 rng(23);
  const FcProblem pr = qnn::test::random_problem(rng, 20, 8, -10, -8);
  qnn::FcBuffers<32, 8> small;
  qnn::FullyConnected fc;
  qnn::FcParams p = pr.params();
  ASSERT_EQ(fc.configure(p, small.memory()), qnn::Status::kOk);

  qnn::FcParams q = p;
  q.in = 33;  // over capacity (the weights vector is large enough to be read, it is not)
  std::vector<std::int8_t> big(33 * 8, 1);
  q.weights = big.data();
  EXPECT_EQ(fc.configure(q, small.memory()), qnn::Status::kOverCapacity);
  EXPECT_FALSE(fc.configured());
  std::int8_t y[8];
  std::int8_t x[33] = {};
  EXPECT_EQ(fc.run(x, y), qnn::Status::kNotConfigured);

  q = p;
  q.out = 9;
  EXPECT_EQ(fc.configure(q, small.memory()), qnn::Status::kOverCapacity);
  q = p;
  q.in = 0;
  EXPECT_EQ(fc.configure(q, small.memory()), qnn::Status::kZeroSize);
  q = p;
  q.weights = nullptr;
  EXPECT_EQ(fc.configure(q, small.memory()), qnn::Status::kNullPointer);

  std::vector<std::int32_t> m = pr.mult;
  m[3] = (1 << 30) - 1;  // below 2^30: not a normalised Q31 multiplier
  q = p;
  q.multiplier = m.data();
  EXPECT_EQ(fc.configure(q, small.memory()), qnn::Status::kMultiplierOutOfRange);
  m[3] = -5;
  EXPECT_EQ(fc.configure(q, small.memory()), qnn::Status::kMultiplierOutOfRange);
  std::vector<std::int32_t> e = pr.expo;
  e[0] = 16;
  q = p;
  q.exponent = e.data();
  EXPECT_EQ(fc.configure(q, small.memory()), qnn::Status::kMultiplierOutOfRange);
  e[0] = -32;
  EXPECT_EQ(fc.configure(q, small.memory()), qnn::Status::kMultiplierOutOfRange);

  q = p;
  q.input_zero_point = 128;
  EXPECT_EQ(fc.configure(q, small.memory()), qnn::Status::kZeroPointOutOfRange);
  q = p;
  q.output_type = qnn::OutputType::kInt16;
  q.output_zero_point = 3;
  EXPECT_EQ(fc.configure(q, small.memory()), qnn::Status::kZeroPointOutOfRange);

  std::vector<std::int32_t> b = pr.bias;
  b[1] = (1 << 30) + 1;
  q = p;
  q.bias = b.data();
  EXPECT_EQ(fc.configure(q, small.memory()), qnn::Status::kBiasOutOfRange);

  if (!qnn::path_available(qnn::Path::kCuda)) {
    EXPECT_EQ(fc.configure(p, small.memory(), qnn::Path::kCuda), qnn::Status::kPathUnavailable);
  }
  EXPECT_STRNE(qnn::to_string(qnn::Status::kMultiplierOutOfRange), qnn::to_string(qnn::Status::kOk));

  // A type mismatch at run time is refused without computing.
  ASSERT_EQ(fc.configure(p, small.memory()), qnn::Status::kOk);
  std::int16_t y16[8];
  EXPECT_EQ(fc.run(x, y16), qnn::Status::kActivationRange);
}

TEST(QnnFc, FusedPathsEveryTailAndGroupRemainder) {
  // The fused x86 kernels (fc_x86_fused.inc) have separate code for: in % 32 (the tail block built
  // by shuffles for in >= 32, by a byte copy below 32), out % 8 (row-major partial group, masked
  // loads and narrowing stores of exactly n values), left shifts present or not (sat_shl skipped),
  // and three output types (int8, int16, and the int32 values of run_raw). Every combination
  // against the scalar reference; x and y live in vectors of exactly in / out values, so the
  // sanitizer build sees any access past them.
  std::mt19937 rng(24);
  const std::size_t ins[] = {1, 3, 4, 5, 15, 16, 17, 31, 32, 33, 47, 48, 63, 64, 65, 71, 95, 96, 97, 128, 191, 192, 300};
  int cases = 0;
  for (std::size_t in : ins) {
    for (std::size_t out = 1; out <= 26; out += (out < 17 ? 1 : 3)) {
      const bool shl = (in + out) % 2 == 0;
      FcProblem pr = qnn::test::random_problem(rng, in, out, shl ? -31 : -14, shl ? 15 : -6);
      qnn::FcParams p = pr.params();
      p.input_zero_point = qnn::test::rand_int_ext(rng, -128, 127);
      p.output_zero_point = qnn::test::rand_int_ext(rng, -128, 127);
      p.relu = out % 3 == 0;
      const std::vector<std::int32_t> want8 = run_fc<std::int8_t>(g_ref_buf, p, qnn::Path::kScalar, pr.x);
      ASSERT_EQ(want8, model(pr, p));
      qnn::FcParams p16 = p;
      p16.output_type = qnn::OutputType::kInt16;
      p16.output_zero_point = 0;
      const std::vector<std::int32_t> want16 = run_fc<std::int16_t>(g_ref_buf, p16, qnn::Path::kScalar, pr.x);
      for (qnn::Path path : qnn::test::paths()) {
        ASSERT_EQ(run_fc<std::int8_t>(g_path_buf, p, path, pr.x), want8)
            << qnn::path_name(path) << " in " << in << " out " << out;
        ASSERT_EQ(run_fc<std::int16_t>(g_path_buf, p16, path, pr.x), want16)
            << qnn::path_name(path) << " in " << in << " out " << out;
        qnn::FullyConnected fc;
        ASSERT_EQ(fc.configure(p16, g_path_buf.memory(), path), qnn::Status::kOk);
        const std::int32_t* raw = nullptr;
        ASSERT_EQ(fc.run_raw(pr.x.data(), raw), qnn::Status::kOk);
        ASSERT_EQ(std::vector<std::int32_t>(raw, raw + out), want16) << qnn::path_name(path) << " run_raw";
        ++cases;
      }
    }
  }
  EXPECT_GT(cases, 0);
}

TEST(QnnFc, FusedPathsStoreFullGroupsInterleaved) {
  // QNN-003 on the fused x86 paths: each full group of 8 rows is interleaved in 4-byte chunks
  // (row j of the group at bytes 4j..4j+3 of each 32-byte chunk); the last out % 8 rows are
  // row-major; padding is zero; the buffer size is the row-major one.
  std::mt19937 rng(25);
  FcProblem pr = qnn::test::random_problem(rng, 45, 19, -10, -8);
  const qnn::FcParams p = pr.params();
  bool any = false;
  for (qnn::Path path : {qnn::Path::kAvx2, qnn::Path::kAvxVnni}) {
    if (!qnn::path_available(path)) continue;
    any = true;
    qnn::FullyConnected fc;
    ASSERT_EQ(fc.configure(p, g_ref_buf.memory(), path), qnn::Status::kOk);
    ASSERT_EQ(fc.stride(), 64u);
    for (std::size_t o = 0; o < 19; ++o) {
      for (std::size_t i = 0; i < 64; ++i) {
        const std::size_t at = o < 16 ? o / 8 * 8 * 64 + i / 4 * 32 + o % 8 * 4 + i % 4 : o * 64 + i;
        const std::int8_t want = i < 45 ? pr.w[o * 45 + i] : std::int8_t{0};
        ASSERT_EQ(fc.padded_weights()[at], want) << qnn::path_name(path) << " o " << o << " i " << i;
      }
    }
  }
  if (!any) GTEST_SKIP() << "no fused x86 path on this machine";
}
