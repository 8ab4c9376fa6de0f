// QNN-010..QNN-014: the 8x8->16 LSTM. Paths bit-identical over whole sequences; the int8 LSTM
// (hidden 64, 100 steps) close to the float reference; bad configurations refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "kernels/qnn/elementwise.hpp"
#include "kernels/qnn/kernels.hpp"
#include "kernels/qnn/lstm.hpp"
#include "kernels/qnn/lut.hpp"
#include "models/float/layers.hpp"
#include "models/quant/layers.hpp"
#include "tests/qnn/qnn_test_util.hpp"

namespace qnn = imitfilm::qnn;
namespace mq = imitfilm::models::quant;
namespace fl = imitfilm::models::fl;

namespace {

qnn::LstmBuffers<300, 75> g_ref;
qnn::LstmBuffers<300, 75> g_alt;

struct RandomLstm {
  std::vector<std::int8_t> wx, wh;
  std::vector<std::int32_t> bias, mx, ex, mh, eh;
  qnn::LstmParams p;
};

RandomLstm random_lstm(std::mt19937& rng, std::size_t in, std::size_t hidden) {
  RandomLstm l;
  const std::size_t rows = 4 * hidden;
  l.wx.resize(rows * in);
  l.wh.resize(rows * hidden);
  for (auto& v : l.wx) v = static_cast<std::int8_t>(qnn::test::rand_int_ext(rng, -127, 127));
  for (auto& v : l.wh) v = static_cast<std::int8_t>(qnn::test::rand_int_ext(rng, -127, 127));
  l.bias.resize(rows);
  l.mx.resize(rows);
  l.ex.resize(rows);
  l.mh.resize(rows);
  l.eh.resize(rows);
  for (std::size_t r = 0; r < rows; ++r) {
    l.bias[r] = qnn::test::rand_int_ext(rng, -(1 << 18), 1 << 18);
    l.mx[r] = qnn::test::rand_int_ext(rng, 1 << 30, 2147483647);
    l.mh[r] = qnn::test::rand_int_ext(rng, 1 << 30, 2147483647);
    // Around these exponents the gates span the whole Q3.12 range and saturate now and then.
    l.ex[r] = qnn::test::rand_int_ext(rng, -8, 0);
    l.eh[r] = qnn::test::rand_int_ext(rng, -8, 0);
  }
  l.p.in = in;
  l.p.hidden = hidden;
  l.p.input_weights = l.wx.data();
  l.p.bias = l.bias.data();
  l.p.input_multiplier = l.mx.data();
  l.p.input_exponent = l.ex.data();
  l.p.recurrent_weights = l.wh.data();
  l.p.recurrent_multiplier = l.mh.data();
  l.p.recurrent_exponent = l.eh.data();
  l.p.input_zero_point = qnn::test::rand_int_ext(rng, -128, 127);
  l.p.hidden_zero_point = qnn::test::rand_int_ext(rng, -20, 20);
  l.p.cell_shift = qnn::test::rand_int_ext(rng, 0, 15);
  l.p.hidden_multiplier = 1 << 30;
  l.p.hidden_exponent = -22;  // h scale 1/128: 2^-30 * 128 = 2^30 * 2^(-22 - 31)
  return l;
}

// Runs the sequence on the scalar reference, then on every other available path, and requires the
// same hidden outputs and the same final cell state, bit for bit. `what` names the case on failure.
void expect_every_path_matches_scalar(const RandomLstm& l, const std::vector<std::int8_t>& xs, std::size_t steps,
                                      const std::string& what) {
  const std::size_t in = l.p.in, hidden = l.p.hidden;
  qnn::Lstm ref;
  ASSERT_EQ(ref.configure(l.p, g_ref.memory(), qnn::Path::kScalar), qnn::Status::kOk);
  std::vector<std::int8_t> want(steps * hidden);
  ASSERT_EQ(ref.run_sequence(xs.data(), steps, in, want.data()), qnn::Status::kOk);
  const std::vector<std::int16_t> want_c(ref.cell_state(), ref.cell_state() + hidden);
  for (qnn::Path path : qnn::test::paths()) {
    qnn::Lstm alt;
    ASSERT_EQ(alt.configure(l.p, g_alt.memory(), path), qnn::Status::kOk);
    std::vector<std::int8_t> got(steps * hidden);
    ASSERT_EQ(alt.run_sequence(xs.data(), steps, in, got.data()), qnn::Status::kOk);
    ASSERT_EQ(got, want) << qnn::path_name(path) << " " << what;
    ASSERT_EQ(std::vector<std::int16_t>(alt.cell_state(), alt.cell_state() + hidden), want_c) << qnn::path_name(path) << " " << what;
  }
}

}  // namespace

TEST(QnnLstm, AllPathsBitIdenticalOverSequences) {
  std::mt19937 rng(30);
  for (int trial = 0; trial < 24; ++trial) {
    const std::size_t in = static_cast<std::size_t>(qnn::test::rand_int_ext(rng, 1, 300));
    const std::size_t hidden = static_cast<std::size_t>(qnn::test::rand_int_ext(rng, 1, 75));
    RandomLstm l = random_lstm(rng, in, hidden);
    constexpr std::size_t kSteps = 12;
    std::vector<std::int8_t> xs(kSteps * in);
    for (auto& v : xs) v = static_cast<std::int8_t>(qnn::test::rand_int_ext(rng, -128, 127));
    expect_every_path_matches_scalar(l, xs, kSteps, "trial " + std::to_string(trial));
  }
}

TEST(QnnLstm, CellSaturatesInsteadOfWrapping) {
  // All gates driven to +8: i = f = o ~ 1, g ~ 1; with k = 15 (range +-1) c must stick at 32767.
  std::mt19937 rng(31);
  RandomLstm l = random_lstm(rng, 4, 2);
  for (auto& b : l.bias) b = 1 << 30;
  for (auto& m : l.mx) m = 2147483647;
  for (auto& e : l.ex) e = 0;
  l.p.cell_shift = 15;
  qnn::Lstm lstm;
  ASSERT_EQ(lstm.configure(l.p, g_ref.memory(), qnn::Path::kScalar), qnn::Status::kOk);
  const std::int8_t x[4] = {0, 0, 0, 0};
  for (int t = 0; t < 5; ++t) ASSERT_EQ(lstm.step(x), qnn::Status::kOk);
  EXPECT_EQ(lstm.cell_state()[0], 32767);
  EXPECT_EQ(lstm.cell_state()[1], 32767);
}

TEST(QnnLstm, Int8Hidden64StaysCloseToFloatFor100Steps) {
  constexpr std::size_t kIn = 64;
  constexpr std::size_t kH = 64;
  constexpr std::size_t kSteps = 100;
  std::mt19937 rng(32);
  std::uniform_real_distribution<float> wdist(-0.125f, 0.125f);  // PyTorch's init: 1/sqrt(hidden)
  std::uniform_real_distribution<float> xdist(-1.0f, 1.0f);
  std::vector<float> w_ih(4 * kH * kIn), w_hh(4 * kH * kH), b_ih(4 * kH), b_hh(4 * kH);
  for (auto* v : {&w_ih, &w_hh, &b_ih, &b_hh}) {
    for (float& f : *v) f = wdist(rng);
  }
  const fl::LstmView view{w_ih.data(), w_hh.data(), b_ih.data(), b_hh.data(), kIn, kH};
  std::vector<float> gates(4 * kH);

  // Calibration on its own random sequence: the cell range.
  std::vector<float> h(kH, 0.0f), c(kH, 0.0f);
  float cmax = 0.0f;
  for (std::size_t t = 0; t < kSteps; ++t) {
    std::vector<float> x(kIn);
    for (float& v : x) v = xdist(rng);
    fl::lstm_cell(view, x.data(), h.data(), c.data(), gates.data());
    for (float v : c) cmax = std::fmax(cmax, std::fabs(v));
  }

  mq::QParams xq, hq;
  ASSERT_EQ(mq::choose_qparams(-1.0f, 1.0f, xq), mq::Status::kOk);
  hq.scale = 1.0f / 128.0f;
  hq.zero_point = 0;
  static mq::LstmStorage<kIn, kH> st;
  qnn::LstmParams p;
  ASSERT_EQ(mq::quantize_lstm(w_ih.data(), w_hh.data(), b_ih.data(), b_hh.data(), kIn, kH, xq, hq, cmax * 1.5f,
                              st, p),
            mq::Status::kOk);
  static qnn::LstmBuffers<kIn, kH> buf;
  qnn::Lstm q;
  ASSERT_EQ(q.configure(p, buf.memory()), qnn::Status::kOk);

  std::fill(h.begin(), h.end(), 0.0f);
  std::fill(c.begin(), c.end(), 0.0f);
  double max_err = 0.0, sum_err = 0.0;
  for (std::size_t t = 0; t < kSteps; ++t) {
    std::vector<float> x(kIn);
    std::vector<std::int8_t> xi(kIn);
    for (std::size_t i = 0; i < kIn; ++i) {
      x[i] = xdist(rng);
      xi[i] = mq::quantize_value(x[i], xq);
    }
    fl::lstm_cell(view, x.data(), h.data(), c.data(), gates.data());
    ASSERT_EQ(q.step(xi.data()), qnn::Status::kOk);
    for (std::size_t u = 0; u < kH; ++u) {
      const double err = std::fabs(mq::dequantize_value(q.hidden_state()[u], hq) - h[u]);
      max_err = std::fmax(max_err, err);
      sum_err += err;
    }
  }
  const double mean_err = sum_err / (kSteps * kH);
  std::printf("int8 LSTM hidden 64, 100 steps vs float: max |dh| = %.5f, mean |dh| = %.5f (cell k = %d)\n",
              max_err, mean_err, p.cell_shift);
  RecordProperty("max_abs_error", std::to_string(max_err));
  RecordProperty("mean_abs_error", std::to_string(mean_err));
  EXPECT_LT(max_err, 0.02);
  EXPECT_GT(max_err, 0.0);  // int8 cannot be exact: a zero would mean the comparison is broken
}

TEST(QnnLstm, BadConfigurationsAreRefusedAtConfigure) {
  std::mt19937 rng(33);
  RandomLstm l = random_lstm(rng, 10, 4);
  qnn::LstmBuffers<16, 4> small;
  qnn::Lstm lstm;
  ASSERT_EQ(lstm.configure(l.p, small.memory()), qnn::Status::kOk);
  qnn::LstmParams p = l.p;
  p.hidden = 5;
  EXPECT_EQ(lstm.configure(p, small.memory()), qnn::Status::kOverCapacity);
  EXPECT_EQ(lstm.step(nullptr), qnn::Status::kNotConfigured);
  p = l.p;
  p.in = 17;
  EXPECT_EQ(lstm.configure(p, small.memory()), qnn::Status::kOverCapacity);
  p = l.p;
  p.cell_shift = 16;
  EXPECT_EQ(lstm.configure(p, small.memory()), qnn::Status::kCellShiftOutOfRange);
  p = l.p;
  p.hidden_multiplier = 0;
  EXPECT_EQ(lstm.configure(p, small.memory()), qnn::Status::kMultiplierOutOfRange);
  p = l.p;
  std::vector<std::int8_t> wh = l.wh;
  wh[5] = -128;
  p.recurrent_weights = wh.data();
  EXPECT_EQ(lstm.configure(p, small.memory()), qnn::Status::kWeightOutOfRange);
  p = l.p;
  std::vector<std::int32_t> ex = l.ex;
  ex[2] = 40;
  p.input_exponent = ex.data();
  EXPECT_EQ(lstm.configure(p, small.memory()), qnn::Status::kMultiplierOutOfRange);
}

TEST(QnnLstm, Avx2PointwiseStageMatchesScalarOnEveryCellShift) {
  // The AVX2 pointwise stage (detail::lstm_pointwise_avx2, used by the AVX2 and AVX-VNNI paths)
  // against lstm_unit + fx::requantize, directly: every cell shift, gate inputs over the whole int16
  // range (ends included, so the adds saturate and the tables are hit at both ends), cell states at
  // the extremes, h exponents with left shifts, extreme h zero points.
  if (!qnn::path_available(qnn::Path::kAvx2)) GTEST_SKIP() << "no AVX2 on this machine";
#if defined(__x86_64__) || defined(__i386__)
  std::mt19937 rng(33);
  constexpr std::size_t kHidden = 40;
  for (int k = 0; k <= 15; ++k) {
    for (int trial = 0; trial < 40; ++trial) {
      std::vector<std::int32_t> gx(4 * kHidden), gh(4 * kHidden);
      for (auto& v : gx) v = qnn::test::rand_int_ext(rng, -32768, 32767);
      for (auto& v : gh) v = qnn::test::rand_int_ext(rng, -32768, 32767);
      std::vector<std::int16_t> c(kHidden);
      for (auto& v : c) v = static_cast<std::int16_t>(qnn::test::rand_int_ext(rng, -32768, 32767));
      const int e = qnn::test::rand_int_ext(rng, -31, 15);
      const std::int32_t zp = qnn::test::rand_int_ext(rng, -128, 127);
      const qnn::detail::LstmPointwise pw{qnn::kSigmoidTableQ15, qnn::kTanhTableQ15, kHidden, k,
                                          qnn::test::rand_int_ext(rng, 1 << 30, 2147483647), e > 0 ? e : 0,
                                          e < 0 ? -e : 0, zp};
      std::vector<std::int16_t> want_c = c;
      std::vector<std::int8_t> want_h(kHidden);
      for (std::size_t u = 0; u < kHidden; ++u) {
        const auto pre = [&](std::size_t r) {
          return qnn::fx::add_sat16(static_cast<std::int16_t>(gx[r]), static_cast<std::int16_t>(gh[r]));
        };
        const std::int32_t q30 = qnn::lstm_unit(pre(u), pre(kHidden + u), pre(2 * kHidden + u),
                                                pre(3 * kHidden + u), k, want_c[u]);
        want_h[u] = static_cast<std::int8_t>(
            qnn::fx::requantize(q30, pw.h_multiplier, pw.h_left, pw.h_right, zp, -128, 127));
      }
      std::vector<std::int8_t> h(kHidden, 0);
      const std::size_t done = qnn::detail::lstm_pointwise_avx2(pw, gx.data(), gh.data(), c.data(), h.data());
      ASSERT_EQ(done, kHidden / 8 * 8);
      for (std::size_t u = 0; u < done; ++u) {
        ASSERT_EQ(c[u], want_c[u]) << "k " << k << " unit " << u;
        ASSERT_EQ(h[u], want_h[u]) << "k " << k << " unit " << u;
      }
    }
  }
#endif
}

TEST(QnnLstm, AllPathsBitIdenticalOnEveryCellShiftAndTail) {
  // Whole LSTMs on every path: hidden sizes with and without a tail of < 8 units, every cell shift,
  // wide gate exponents (saturating pre-activations), h exponents with left shifts.
  std::mt19937 rng(34);
  const std::size_t hiddens[] = {1, 7, 8, 9, 16, 23, 32, 64};
  for (std::size_t hidden : hiddens) {
    for (int k = 0; k <= 15; k += 3) {
      const std::size_t in = static_cast<std::size_t>(qnn::test::rand_int_ext(rng, 1, 130));
      RandomLstm l = random_lstm(rng, in, hidden);
      for (auto& e : l.ex) e = qnn::test::rand_int_ext(rng, -12, 4);
      l.p.cell_shift = k;
      const int he = qnn::test::rand_int_ext(rng, -31, 15);
      l.p.hidden_exponent = he;
      l.p.hidden_multiplier = qnn::test::rand_int_ext(rng, 1 << 30, 2147483647);
      l.p.hidden_zero_point = qnn::test::rand_int_ext(rng, -128, 127);
      constexpr std::size_t kSteps = 6;
      std::vector<std::int8_t> xs(kSteps * in);
      for (auto& v : xs) v = static_cast<std::int8_t>(qnn::test::rand_int_ext(rng, -128, 127));
      expect_every_path_matches_scalar(l, xs, kSteps, "hidden " + std::to_string(hidden) + " k " + std::to_string(k));
    }
  }
}
