// Bad input (KLT-020, KLT-021): a clear whole-call error or a clear per-point status, never a
// crash or an out-of-buffer read (this binary also runs under ASan/UBSan in host-debug).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "kernels/klt/pyramid.hpp"
#include "kernels/klt/tracker.hpp"

namespace klt = imitfilm::klt;

namespace {
std::vector<uint8_t> texture(int w, int h) {
  std::vector<uint8_t> v(static_cast<size_t>(w * h));
  uint32_t s = 12345;
  for (auto& p : v) {
    s = s * 1103515245u + 12345u;
    p = static_cast<uint8_t>(s >> 24);
  }
  return v;
}
}  // namespace

TEST(KltBadInput, ImageErrors) {
  static klt::Pyramid p;
  const std::vector<uint8_t> img = texture(700, 500);
  EXPECT_EQ(p.build(klt::ImageView{nullptr, 64, 64, 64}, 3, 21), klt::Status::kEmptyImage);
  EXPECT_EQ(p.build(klt::ImageView{img.data(), 0, 64, 64}, 3, 21), klt::Status::kEmptyImage);
  EXPECT_EQ(p.build(klt::ImageView{img.data(), 64, 0, 64}, 3, 21), klt::Status::kEmptyImage);
  EXPECT_EQ(p.build(klt::ImageView{img.data(), 700, 480, 700}, 3, 21), klt::Status::kImageTooLarge);
  EXPECT_EQ(p.build(klt::ImageView{img.data(), 640, 481, 640}, 3, 21), klt::Status::kImageTooLarge);
  EXPECT_EQ(p.build(klt::ImageView{img.data(), 64, 64, 32}, 3, 21), klt::Status::kBadStride);
  EXPECT_EQ(p.build(klt::ImageView{img.data(), 64, 64, 64}, 5, 21), klt::Status::kBadParameter);
  EXPECT_EQ(p.build(klt::ImageView{img.data(), 64, 64, 64}, 3, 2), klt::Status::kBadParameter);
  EXPECT_EQ(p.build(klt::ImageView{img.data(), 64, 64, 64}, 3, 32), klt::Status::kBadParameter);
  EXPECT_FALSE(p.built());
}

TEST(KltBadInput, WholeCallErrors) {
  static klt::Pyramid a;
  static klt::Pyramid b;
  static klt::Pyramid c;
  static klt::Pyramid unbuilt;
  const std::vector<uint8_t> img = texture(640, 480);
  ASSERT_EQ(a.build(klt::ImageView{img.data(), 640, 480, 640}, 3, 21), klt::Status::kOk);
  ASSERT_EQ(b.build(klt::ImageView{img.data(), 320, 240, 640}, 3, 21), klt::Status::kOk);
  ASSERT_EQ(c.build(klt::ImageView{img.data(), 640, 480, 640}, 3, 21), klt::Status::kOk);
  std::vector<klt::Point2f> in(klt::kMaxPoints + 1, klt::Point2f{100, 100});
  std::vector<klt::Point2f> out(in.size(), klt::Point2f{-7, -7});
  std::vector<klt::PointStatus> st(in.size(), klt::PointStatus::kSmallEigen);
  klt::KltParams prm;
  EXPECT_EQ(klt::track(a, b, in.data(), 10, prm, out.data(), st.data(), nullptr), klt::Status::kSizeMismatch);
  EXPECT_EQ(klt::track(a, unbuilt, in.data(), 10, prm, out.data(), st.data(), nullptr), klt::Status::kPyramidNotBuilt);
  EXPECT_EQ(klt::track(a, c, in.data(), klt::kMaxPoints + 1, prm, out.data(), st.data(), nullptr),
            klt::Status::kTooManyPoints);
  EXPECT_EQ(out[0].x, -7.0f) << "a rejected call leaves the outputs alone";
  klt::KltParams bad = prm;
  bad.max_iters = 101;
  EXPECT_EQ(klt::track(a, c, in.data(), 10, bad, out.data(), st.data(), nullptr), klt::Status::kBadParameter);
  bad = prm;
  bad.eps = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(klt::track(a, c, in.data(), 10, bad, out.data(), st.data(), nullptr), klt::Status::kBadParameter);
  bad = prm;
  bad.win = 23;  // larger than the 21 the pyramids were built for (KLT-026)
  EXPECT_EQ(klt::track(a, c, in.data(), 10, bad, out.data(), st.data(), nullptr), klt::Status::kBadParameter);
  EXPECT_EQ(klt::track(a, c, in.data(), klt::kMaxPoints, prm, out.data(), st.data(), nullptr), klt::Status::kOk);
  for (klt::Path path : {klt::Path::kSse41, klt::Path::kAvx2, klt::Path::kNeon}) {
    bad = prm;
    bad.path = path;
    const klt::Status s = klt::track(a, c, in.data(), 10, bad, out.data(), st.data(), nullptr);
    EXPECT_EQ(s, klt::path_available(path) ? klt::Status::kOk : klt::Status::kPathUnavailable);
  }
}

// KLT-026: a window smaller than the pyramids' is tracked in them, bit for bit as on pyramids built
// for it (the larger border holds the smaller one's values), on every available path.
TEST(KltBadInput, KLT026_ASmallerWindowTracksAsOnPyramidsBuiltForIt) {
  static klt::Pyramid big0, big1, small0, small1;
  std::vector<uint8_t> img0(640 * 480), img1(640 * 480);
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 640; ++x) {
      // A smooth texture, moved 2 px right and 1 px down between the frames.
      const auto at = [](double u, double v) {
        return static_cast<uint8_t>(128 + 60 * std::sin(u * 0.21 + v * 0.05) + 50 * std::cos(v * 0.17 - u * 0.08));
      };
      img0[static_cast<size_t>(y * 640 + x)] = at(x, y);
      img1[static_cast<size_t>(y * 640 + x)] = at(x - 2, y - 1);
    }
  }
  const klt::ImageView v0{img0.data(), 640, 480, 640}, v1{img1.data(), 640, 480, 640};
  ASSERT_EQ(big0.build(v0, 2, 21), klt::Status::kOk);
  ASSERT_EQ(big1.build(v1, 2, 21), klt::Status::kOk);
  ASSERT_EQ(small0.build(v0, 2, 9), klt::Status::kOk);
  ASSERT_EQ(small1.build(v1, 2, 9), klt::Status::kOk);
  std::vector<klt::Point2f> in;
  for (int k = 0; k < 60; ++k) in.push_back(klt::Point2f{20.3f + 10.0f * static_cast<float>(k), 15.6f + 7.0f * static_cast<float>(k)});
  for (klt::Path path : {klt::Path::kScalar, klt::Path::kSse41, klt::Path::kAvx2, klt::Path::kNeon}) {
    if (!klt::path_available(path)) continue;
    klt::KltParams prm;
    prm.win = 9;
    prm.levels = 2;
    prm.path = path;
    std::vector<klt::Point2f> in_big(60), in_small(60);
    std::vector<klt::PointStatus> s_big(60), s_small(60);
    std::vector<float> e_big(60), e_small(60);
    ASSERT_EQ(klt::track(big0, big1, in.data(), 60, prm, in_big.data(), s_big.data(), e_big.data()), klt::Status::kOk);
    ASSERT_EQ(klt::track(small0, small1, in.data(), 60, prm, in_small.data(), s_small.data(), e_small.data()), klt::Status::kOk);
    int tracked = 0;
    for (int k = 0; k < 60; ++k) {
      EXPECT_EQ(s_big[k], s_small[k]) << k;
      EXPECT_EQ(in_big[k].x, in_small[k].x) << k;
      EXPECT_EQ(in_big[k].y, in_small[k].y) << k;
      EXPECT_EQ(e_big[k], e_small[k]) << k;
      if (s_big[k] == klt::PointStatus::kTracked) {
        ++tracked;
        EXPECT_NEAR(in_big[k].x - in[k].x, 2.0f, 0.05f) << k;
        EXPECT_NEAR(in_big[k].y - in[k].y, 1.0f, 0.05f) << k;
      }
    }
    EXPECT_GE(tracked, 50);
  }
}

TEST(KltBadInput, PerPointStatus) {
  static klt::Pyramid a;
  static klt::Pyramid b;
  const std::vector<uint8_t> img = texture(160, 120);
  ASSERT_EQ(a.build(klt::ImageView{img.data(), 160, 120, 160}, 2, 21), klt::Status::kOk);
  ASSERT_EQ(b.build(klt::ImageView{img.data(), 160, 120, 160}, 2, 21), klt::Status::kOk);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<klt::Point2f> in = {{nan, 10},    {10, nan},    {inf, 10},   {-inf, -inf}, {1e30f, 5},
                                        {-1e9f, 5},   {-500, 50},   {5000, 50},  {80, -400},   {80, 9000},
                                        {80.5f, 60.5f}, {-5.0f, 60.0f}, {164.0f, 60.0f}};
  const klt::PointStatus expect[] = {
      klt::PointStatus::kInvalidInput, klt::PointStatus::kInvalidInput, klt::PointStatus::kInvalidInput,
      klt::PointStatus::kInvalidInput, klt::PointStatus::kInvalidInput, klt::PointStatus::kInvalidInput,
      klt::PointStatus::kOutOfBounds,  klt::PointStatus::kOutOfBounds,  klt::PointStatus::kOutOfBounds,
      klt::PointStatus::kOutOfBounds,  klt::PointStatus::kTracked,      klt::PointStatus::kLeftImage,
      klt::PointStatus::kLeftImage};
  for (klt::Path path : {klt::Path::kScalar, klt::Path::kAuto}) {
    std::vector<klt::Point2f> out(in.size());
    std::vector<klt::PointStatus> st(in.size());
    std::vector<float> err(in.size(), -1.0f);
    klt::KltParams prm;
    prm.levels = 2;
    prm.check_in_image = true;
    prm.path = path;
    ASSERT_EQ(klt::track(a, b, in.data(), static_cast<int32_t>(in.size()), prm, out.data(), st.data(), err.data()),
              klt::Status::kOk);
    for (size_t i = 0; i < in.size(); ++i) {
      EXPECT_EQ(st[i], expect[i]) << "point " << i << ": " << klt::to_string(st[i]);
      EXPECT_TRUE(std::isfinite(err[i]));
    }
    // Identical frames: the in-image point does not move.
    EXPECT_NEAR(out[10].x, 80.5f, 1e-3f);
    EXPECT_NEAR(out[10].y, 60.5f, 1e-3f);
  }
}

TEST(KltBadInput, FlatImageLosesPointsByEigenvalue) {
  static klt::Pyramid a;
  const std::vector<uint8_t> flat(64 * 64, 128);
  ASSERT_EQ(a.build(klt::ImageView{flat.data(), 64, 64, 64}, 3, 21), klt::Status::kOk);
  EXPECT_EQ(a.levels_above_base(), 1) << "16x16 would not exceed the window, as in OpenCV";
  const klt::Point2f in{32, 32};
  klt::Point2f out{};
  klt::PointStatus st{};
  ASSERT_EQ(klt::track(a, a, &in, 1, klt::KltParams{}, &out, &st, nullptr), klt::Status::kOk);
  EXPECT_EQ(st, klt::PointStatus::kSmallEigen);
}

TEST(KltBadInput, TinyImages) {
  static klt::Pyramid a;
  for (int w = 1; w <= 4; ++w) {
    const std::vector<uint8_t> img = texture(w, w + 1);
    ASSERT_EQ(a.build(klt::ImageView{img.data(), w, w + 1, w}, 3, 21), klt::Status::kOk);
    const klt::Point2f in{0.5f, 0.5f};
    klt::Point2f out{};
    klt::PointStatus st{};
    float err = 0;
    EXPECT_EQ(klt::track(a, a, &in, 1, klt::KltParams{}, &out, &st, &err), klt::Status::kOk);
  }
}
