// FAPP-001..FAPP-004: the film configuration record (film/app/film_config.hpp): bit-exact round
// trip, every bad input refused with the status that says why, the output untouched on failure,
// and no byte of a valid record that, flipped, crashes the decoder or slips an invalid value past it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include "film/app/film_config.hpp"
#include "film_app_test_util.hpp"

namespace imitfilm::film::app {
namespace {

constexpr std::uint64_t kDigest = 0x0123456789ABCDEFull;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

std::uint32_t bits(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}
std::uint32_t f32_bits(double d) { return bits(static_cast<float>(d)); }

// Field-by-field equality (FilmConfig has padding: no memcmp of the struct).
bool same(const FilmConfig& a, const FilmConfig& b) {
  return bits(static_cast<float>(a.intrinsics.fx_px)) == bits(static_cast<float>(b.intrinsics.fx_px)) &&
         a.intrinsics.fx_px == b.intrinsics.fx_px && a.intrinsics.fy_px == b.intrinsics.fy_px &&
         a.intrinsics.cx_px == b.intrinsics.cx_px && a.intrinsics.cy_px == b.intrinsics.cy_px &&
         a.intrinsics.width_px == b.intrinsics.width_px && a.intrinsics.height_px == b.intrinsics.height_px &&
         a.subject_height_m == b.subject_height_m && a.has_first_box == b.has_first_box &&
         bits(a.first_box.cx) == bits(b.first_box.cx) && bits(a.first_box.cy) == bits(b.first_box.cy) &&
         bits(a.first_box.w) == bits(b.first_box.w) && bits(a.first_box.h) == bits(b.first_box.h) &&
         a.framing_gain == b.framing_gain && a.framing_dead_band_rad == b.framing_dead_band_rad &&
         a.inject_task == b.inject_task && a.inject_every == b.inject_every && a.inject_cost_us == b.inject_cost_us &&
         a.style_file_size == b.style_file_size && std::memcmp(a.style_file, b.style_file, sizeof a.style_file) == 0 &&
         a.action_override_count == b.action_override_count &&
         std::memcmp(a.action_override_crc, b.action_override_crc, sizeof a.action_override_crc) == 0;
}

std::vector<std::uint8_t> encode(const FilmConfig& c) {
  std::vector<std::uint8_t> out(kMaxFilmConfigBytes);
  std::size_t n = 0;
  EXPECT_EQ(encode_film_config(c, out.data(), out.size(), n), FilmConfigStatus::kOk);
  out.resize(n);
  return out;
}

// A sentinel output: a valid configuration that differs from the one under test in every field.
FilmConfig sentinel() {
  FilmConfig s;
  EXPECT_TRUE(testing::make_config(s, 0xFEEDull, 3));
  s.intrinsics.fx_px = 400.0;
  s.subject_height_m = 2.0;
  s.has_first_box = false;
  s.framing_gain = 0.25;
  s.inject_task = 0xFFFFFFFFu;
  return s;
}

class FilmConfigCodec : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(testing::make_config(config_, kDigest)); }
  FilmConfig config_;
};

TEST_F(FilmConfigCodec, FAPP001_RoundTripIsBitExact) {
  // Values that are not exact in f32: the record holds their f32 rounding, and a second round trip
  // changes nothing.
  config_.intrinsics.fx_px = 373.1234567;
  config_.subject_height_m = 1.7777777;
  config_.framing_gain = 0.3333333333;
  config_.framing_dead_band_rad = 0.1;
  const std::vector<std::uint8_t> a = encode(config_);
  ASSERT_EQ(a.size(), kFilmConfigHeaderBytes + config_.style_file_size);
  EXPECT_EQ(std::memcmp(a.data(), "IMFA", 4), 0);
  FilmConfig d;
  ASSERT_EQ(decode_film_config(a.data(), a.size(), d), FilmConfigStatus::kOk);
  EXPECT_EQ(f32_bits(d.intrinsics.fx_px), f32_bits(config_.intrinsics.fx_px));
  EXPECT_EQ(d.intrinsics.fx_px, static_cast<double>(static_cast<float>(config_.intrinsics.fx_px)));
  EXPECT_EQ(d.intrinsics.fy_px, config_.intrinsics.fy_px);  // exact in f32
  EXPECT_EQ(d.intrinsics.cx_px, config_.intrinsics.cx_px);
  EXPECT_EQ(d.intrinsics.cy_px, config_.intrinsics.cy_px);
  EXPECT_EQ(d.intrinsics.width_px, 640);
  EXPECT_EQ(d.intrinsics.height_px, 480);
  EXPECT_EQ(d.subject_height_m, static_cast<double>(static_cast<float>(config_.subject_height_m)));
  EXPECT_TRUE(d.has_first_box);
  EXPECT_EQ(bits(d.first_box.cx), bits(config_.first_box.cx));
  EXPECT_EQ(bits(d.first_box.cy), bits(config_.first_box.cy));
  EXPECT_EQ(bits(d.first_box.w), bits(config_.first_box.w));
  EXPECT_EQ(bits(d.first_box.h), bits(config_.first_box.h));
  EXPECT_EQ(d.framing_gain, static_cast<double>(static_cast<float>(config_.framing_gain)));
  EXPECT_EQ(d.framing_dead_band_rad, static_cast<double>(static_cast<float>(config_.framing_dead_band_rad)));
  EXPECT_EQ(d.inject_task, 5u);
  EXPECT_EQ(d.inject_every, 7u);
  EXPECT_EQ(d.inject_cost_us, 1234u);
  ASSERT_EQ(d.style_file_size, config_.style_file_size);
  EXPECT_EQ(std::memcmp(d.style_file, config_.style_file, d.style_file_size), 0);
  const std::vector<std::uint8_t> b = encode(d);
  EXPECT_EQ(a, b);
  FilmConfig d2;
  ASSERT_EQ(decode_film_config(b.data(), b.size(), d2), FilmConfigStatus::kOk);
  EXPECT_TRUE(same(d, d2));
}

TEST_F(FilmConfigCodec, FAPP001_RoundTripWithoutFirstBoxAndWithTheLargestStyleFile) {
  ASSERT_TRUE(testing::make_config(config_, kDigest, kMaxSegments));
  config_.has_first_box = false;
  config_.inject_task = 0xFFFFFFFFu;
  config_.inject_every = 0;
  const std::vector<std::uint8_t> a = encode(config_);
  EXPECT_EQ(a.size(), kMaxFilmConfigBytes - 1 - 4 * kMaxSegments);  // version 1: no substitute networks
  FilmConfig d;
  ASSERT_EQ(decode_film_config(a.data(), a.size(), d), FilmConfigStatus::kOk);
  EXPECT_FALSE(d.has_first_box);
  EXPECT_EQ(d.inject_task, 0xFFFFFFFFu);
  EXPECT_EQ(encode(d), a);
  // The largest record: a substitute action network for every segment (version 2, FAPP-052).
  config_.action_override_count = kMaxSegments;
  for (std::size_t i = 0; i < kMaxSegments; ++i) {
    config_.action_override_crc[i] = 0x9E3779B9u * static_cast<std::uint32_t>(i + 1);
  }
  const std::vector<std::uint8_t> largest = encode(config_);
  EXPECT_EQ(largest.size(), kMaxFilmConfigBytes);
  FilmConfig e;
  ASSERT_EQ(decode_film_config(largest.data(), largest.size(), e), FilmConfigStatus::kOk);
  EXPECT_TRUE(same(e, config_));
  EXPECT_EQ(encode(e), largest);
}

TEST_F(FilmConfigCodec, FAPP002_TruncatedOrOverlongRecordsAreRefused) {
  const std::vector<std::uint8_t> a = encode(config_);
  FilmConfig out = sentinel();
  const FilmConfig before = out;
  EXPECT_EQ(decode_film_config(nullptr, a.size(), out), FilmConfigStatus::kTooShort);
  for (std::size_t n = 0; n < a.size(); ++n) {
    ASSERT_EQ(decode_film_config(a.data(), n, out), FilmConfigStatus::kTooShort) << "length " << n;
  }
  std::vector<std::uint8_t> longer = a;
  longer.push_back(0);
  EXPECT_NE(decode_film_config(longer.data(), longer.size(), out), FilmConfigStatus::kOk);
  EXPECT_TRUE(same(out, before));
}

TEST_F(FilmConfigCodec, FAPP002_BadMagicAndOtherVersionAreRefused) {
  std::vector<std::uint8_t> a = encode(config_);
  FilmConfig out = sentinel();
  const FilmConfig before = out;
  for (std::size_t i = 0; i < 4; ++i) {
    std::vector<std::uint8_t> b = a;
    b[i] ^= 0x20;
    EXPECT_EQ(decode_film_config(b.data(), b.size(), out), FilmConfigStatus::kBadMagic) << "byte " << i;
  }
  for (std::uint16_t v : {std::uint16_t{0}, std::uint16_t{kFilmConfigVersionWithOverride + 1}, std::uint16_t{0xFFFF}}) {
    std::vector<std::uint8_t> b = a;
    b[4] = static_cast<std::uint8_t>(v & 0xFF);
    b[5] = static_cast<std::uint8_t>(v >> 8);
    EXPECT_EQ(decode_film_config(b.data(), b.size(), out), FilmConfigStatus::kVersionMismatch) << v;
  }
  EXPECT_TRUE(same(out, before));
}

TEST_F(FilmConfigCodec, FAPP002_StyleFileWithBadCrcOrOtherVersionIsRefused) {
  const std::vector<std::uint8_t> a = encode(config_);
  FilmConfig out = sentinel();
  const FilmConfig before = out;
  // A flipped byte inside a segment: the style file's own CRC catches it.
  {
    std::vector<std::uint8_t> b = a;
    b[kFilmConfigHeaderBytes + kStyleFileHeaderBytes + 40] ^= 0x01;
    EXPECT_EQ(decode_film_config(b.data(), b.size(), out), FilmConfigStatus::kBadStyleFile);
    FilmConfig c = config_;
    c.style_file[kStyleFileHeaderBytes + 40] ^= 0x01;
    StyleFileStatus st = StyleFileStatus::kOk;
    EXPECT_EQ(validate(c, &st), FilmConfigStatus::kBadStyleFile);
    EXPECT_EQ(st, StyleFileStatus::kBadCrc);
  }
  // Another style file version (offset 8 of the style file).
  {
    std::vector<std::uint8_t> b = a;
    b[kFilmConfigHeaderBytes + 8] = static_cast<std::uint8_t>(kStyleFileVersion - 1);
    EXPECT_EQ(decode_film_config(b.data(), b.size(), out), FilmConfigStatus::kBadStyleFile);
    FilmConfig c = config_;
    c.style_file[8] = static_cast<std::uint8_t>(kStyleFileVersion - 1);
    StyleFileStatus st = StyleFileStatus::kOk;
    EXPECT_EQ(validate(c, &st), FilmConfigStatus::kBadStyleFile);
    EXPECT_EQ(st, StyleFileStatus::kVersionMismatch);
  }
  // The style file size field: 0 and one beyond the largest style file.
  for (std::size_t n : {std::size_t{0}, kMaxStyleFileBytes + 1}) {
    std::vector<std::uint8_t> b = a;
    b[6] = static_cast<std::uint8_t>(n & 0xFF);
    b[7] = static_cast<std::uint8_t>(n >> 8);
    EXPECT_EQ(decode_film_config(b.data(), b.size(), out), FilmConfigStatus::kBadStyleFile) << n;
  }
  // No style file at all.
  FilmConfig c = config_;
  c.style_file_size = 0;
  EXPECT_EQ(validate(c), FilmConfigStatus::kBadStyleFile);
  EXPECT_TRUE(same(out, before));
}

TEST_F(FilmConfigCodec, FAPP002_HasBoxFlagOtherThanZeroOrOneIsRefused) {
  std::vector<std::uint8_t> a = encode(config_);
  a[28] = 2;
  FilmConfig out = sentinel();
  const FilmConfig before = out;
  EXPECT_EQ(decode_film_config(a.data(), a.size(), out), FilmConfigStatus::kBadValue);
  EXPECT_TRUE(same(out, before));
}

TEST_F(FilmConfigCodec, FAPP002_EncodeRefusesASmallBuffer) {
  std::vector<std::uint8_t> out(kFilmConfigHeaderBytes + config_.style_file_size);
  std::size_t n = 12345;
  EXPECT_EQ(encode_film_config(config_, out.data(), out.size() - 1, n), FilmConfigStatus::kBufferTooSmall);
  EXPECT_EQ(n, 12345u);
  EXPECT_EQ(encode_film_config(config_, out.data(), out.size(), n), FilmConfigStatus::kOk);
  EXPECT_EQ(n, out.size());
}

// Each bad value: validate() refuses it, encode refuses it, and a record carrying it (patched into
// a valid record's bytes, so the decoder sees it from the wire) is refused with the output untouched.
struct BadValue {
  const char* what;
  std::size_t offset;  // of the f32 in the record
  double value;
  void (*apply)(FilmConfig&, double);
};

void check_bad(const FilmConfig& good, const BadValue& bv) {
  SCOPED_TRACE(bv.what);
  FilmConfig c = good;
  bv.apply(c, bv.value);
  EXPECT_EQ(validate(c), FilmConfigStatus::kBadValue);
  std::vector<std::uint8_t> buf(kMaxFilmConfigBytes);
  std::size_t n = 0;
  EXPECT_EQ(encode_film_config(c, buf.data(), buf.size(), n), FilmConfigStatus::kBadValue);
  std::vector<std::uint8_t> rec = encode(good);
  const float f = static_cast<float>(bv.value);
  std::memcpy(rec.data() + bv.offset, &f, 4);  // little-endian hosts (x86-64, aarch64)
  FilmConfig out = sentinel();
  const FilmConfig before = out;
  EXPECT_EQ(decode_film_config(rec.data(), rec.size(), out), FilmConfigStatus::kBadValue);
  EXPECT_TRUE(same(out, before));
}

TEST_F(FilmConfigCodec, FAPP003_NonFiniteOrNonPositiveIntrinsicsAreRefused) {
  auto fx = [](FilmConfig& c, double v) { c.intrinsics.fx_px = v; };
  auto fy = [](FilmConfig& c, double v) { c.intrinsics.fy_px = v; };
  auto cx = [](FilmConfig& c, double v) { c.intrinsics.cx_px = v; };
  auto cy = [](FilmConfig& c, double v) { c.intrinsics.cy_px = v; };
  for (double v : {0.0, -1.0, -373.0, kNan, kInf, -kInf}) {
    check_bad(config_, {"fx", 8, v, fx});
    check_bad(config_, {"fy", 12, v, fy});
  }
  for (double v : {kNan, kInf, -kInf}) {
    check_bad(config_, {"cx", 16, v, cx});
    check_bad(config_, {"cy", 20, v, cy});
  }
  // The image size is not in the record: the app's camera is 640x480, anything else is refused.
  FilmConfig c = config_;
  c.intrinsics.width_px = 1280;
  EXPECT_EQ(validate(c), FilmConfigStatus::kBadValue);
}

TEST_F(FilmConfigCodec, FAPP003_SubjectHeightOutsideOneToTwoAndAHalfMetresIsRefused) {
  auto h = [](FilmConfig& c, double v) { c.subject_height_m = v; };
  for (double v : {0.0, 0.99, -1.75, 2.51, 100.0, kNan, kInf}) check_bad(config_, {"height", 24, v, h});
  for (double v : {1.0, 2.5}) {
    FilmConfig c = config_;
    c.subject_height_m = v;
    EXPECT_EQ(validate(c), FilmConfigStatus::kOk) << v;
  }
}

TEST_F(FilmConfigCodec, FAPP003_FramingGainOutsideZeroToOneIsRefused) {
  auto g = [](FilmConfig& c, double v) { c.framing_gain = v; };
  auto db = [](FilmConfig& c, double v) { c.framing_dead_band_rad = v; };
  for (double v : {-0.01, 1.01, -kInf, kInf, kNan}) check_bad(config_, {"gain", 45, v, g});
  for (double v : {-0.01, 1.5, kNan}) check_bad(config_, {"dead band", 49, v, db});
  for (double v : {0.0, 1.0}) {
    FilmConfig c = config_;
    c.framing_gain = v;
    EXPECT_EQ(validate(c), FilmConfigStatus::kOk) << v;
  }
}

TEST_F(FilmConfigCodec, FAPP003_FirstBoxOutsideTheImageIsRefused) {
  auto bx = [](FilmConfig& c, double v) { c.first_box.cx = static_cast<float>(v); };
  auto by = [](FilmConfig& c, double v) { c.first_box.cy = static_cast<float>(v); };
  auto bw = [](FilmConfig& c, double v) { c.first_box.w = static_cast<float>(v); };
  auto bh = [](FilmConfig& c, double v) { c.first_box.h = static_cast<float>(v); };
  for (double v : {-1.0, 640.5, 1e9, kNan, -kInf}) check_bad(config_, {"box cx", 29, v, bx});
  for (double v : {-0.5, 480.5, kNan, kInf}) check_bad(config_, {"box cy", 33, v, by});
  for (double v : {0.0, 3.9, -40.0, kNan}) {
    check_bad(config_, {"box w", 37, v, bw});
    check_bad(config_, {"box h", 41, v, bh});
  }
  // Without a first box its fields are not used: nothing to refuse.
  FilmConfig c = config_;
  c.has_first_box = false;
  c.first_box.cx = -100.0f;
  EXPECT_EQ(validate(c), FilmConfigStatus::kOk);
}

// A box of infinite or larger-than-image size is no box in the image either (validate() once
// bounded w and h only from below).
TEST_F(FilmConfigCodec, FAPP003_FirstBoxOfNonFiniteOrLargerThanImageSizeIsRefused) {
  auto bw = [](FilmConfig& c, double v) { c.first_box.w = static_cast<float>(v); };
  auto bh = [](FilmConfig& c, double v) { c.first_box.h = static_cast<float>(v); };
  for (double v : {kInf, 1e30, 641.0}) check_bad(config_, {"box w", 37, v, bw});
  for (double v : {kInf, 1e30, 481.0}) check_bad(config_, {"box h", 41, v, bh});
}

// Every byte of a valid record, flipped in three ways: the decoder never crashes, and either refuses
// the record (output untouched) or returns a configuration that validate() accepts and that
// encodes back to exactly the flipped bytes.
TEST_F(FilmConfigCodec, FAPP004_EveryFlippedByteIsRefusedOrDecodesToAValidConfig) {
  const std::vector<std::uint8_t> a = encode(config_);
  std::size_t refused = 0, accepted = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::uint8_t mask : {std::uint8_t{0x01}, std::uint8_t{0x80}, std::uint8_t{0xFF}}) {
      std::vector<std::uint8_t> b = a;
      b[i] ^= mask;
      FilmConfig out = sentinel();
      const FilmConfig before = out;
      const FilmConfigStatus st = decode_film_config(b.data(), b.size(), out);
      if (st != FilmConfigStatus::kOk) {
        ++refused;
        ASSERT_TRUE(same(out, before)) << "byte " << i << " mask " << int(mask);
        continue;
      }
      ++accepted;
      ASSERT_EQ(validate(out), FilmConfigStatus::kOk) << "byte " << i << " mask " << int(mask);
      // A decoded config encodes again to exactly the flipped bytes (f32 -> double -> f32 is exact).
      std::vector<std::uint8_t> re(kMaxFilmConfigBytes);
      std::size_t n = 0;
      ASSERT_EQ(encode_film_config(out, re.data(), re.size(), n), FilmConfigStatus::kOk) << "byte " << i;
      re.resize(n);
      EXPECT_EQ(re, b) << "byte " << i << " mask " << int(mask);
    }
  }
  // The style file's CRC makes every flip in its part a refusal; the header has accepting flips.
  EXPECT_GT(refused, 3 * config_.style_file_size);
  EXPECT_GT(accepted, 0u);
  std::printf("[film_config] flipped %zu records: %zu refused, %zu accepted and valid\n", refused + accepted, refused,
              accepted);
}

}  // namespace
}  // namespace imitfilm::film::app
