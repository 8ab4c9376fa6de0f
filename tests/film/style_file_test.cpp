// STY-001..STY-003 the style file: round trip; another version, a bad CRC, truncation and impossible
// values are refused with their own status.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "film/style/style_file.hpp"
#include "rt/crc32.hpp"
#include "rt/log_format.hpp"

namespace imitfilm::film {
namespace {

StyleFile sample() {
  StyleFile f;
  f.model_digest = 0x1122334455667788ULL;
  f.n_segments = 2;
  for (std::size_t i = 0; i < 2; ++i) {
    StyleSegment& s = f.segments[i];
    s.style = static_cast<std::uint8_t>(2 + i);
    s.start_s = 7.5f * static_cast<float>(i);
    s.duration_s = 7.5f + static_cast<float>(i);
    for (int k = 0; k < 5; ++k) s.probability[k] = k == s.style ? 0.9f : 0.025f;
    for (std::size_t d = 0; d < kStyleFeatureDim; ++d) s.v[d] = static_cast<std::int8_t>(static_cast<int>(d) - 48 + static_cast<int>(i));
    s.framing_s = 0.2f + 0.05f * static_cast<float>(i);
    s.has_initial_action = i == 1;
    const float a[7] = {0.01f, -0.02f, 0.3f, 0.1f, 0.99f, 0.0f, 0.25f};
    for (int k = 0; k < 7; ++k) s.initial_action[k] = s.has_initial_action ? a[k] : 0.0f;
    s.start_orient[0] = 0.6f;
    s.start_orient[1] = -0.8f;
    s.framing_range[0] = 0.1f;
    s.framing_range[1] = 0.35f;
  }
  return f;
}

TEST(StyleFile, STY001_RoundTrip) {
  std::vector<std::uint8_t> buf(kMaxStyleFileBytes);
  std::size_t n = 0;
  ASSERT_EQ(encode_style_file(sample(), buf.data(), buf.size(), n), StyleFileStatus::kOk);
  EXPECT_EQ(n, kStyleFileHeaderBytes + 2 * kSegmentBytes + 4);
  StyleFile g;
  ASSERT_EQ(decode_style_file(buf.data(), n, g), StyleFileStatus::kOk);
  EXPECT_EQ(g.n_segments, 2u);
  EXPECT_EQ(g.model_digest, 0x1122334455667788ULL);
  EXPECT_EQ(g.segments[1].style, 3);
  EXPECT_FLOAT_EQ(g.segments[1].duration_s, 8.5f);
  EXPECT_EQ(g.segments[1].v[0], -47);
  // Version 2: the demo's framing, its initial action where known, how it starts framing the subject.
  EXPECT_FLOAT_EQ(g.segments[0].framing_s, 0.2f);
  EXPECT_FALSE(g.segments[0].has_initial_action);
  EXPECT_TRUE(g.segments[1].has_initial_action);
  EXPECT_FLOAT_EQ(g.segments[1].initial_action[2], 0.3f);
  EXPECT_FLOAT_EQ(g.segments[1].initial_action[6], 0.25f);
  EXPECT_FLOAT_EQ(g.segments[1].start_orient[1], -0.8f);
  EXPECT_FLOAT_EQ(g.segments[1].framing_range[0], 0.1f);
  EXPECT_FLOAT_EQ(g.segments[1].framing_range[1], 0.35f);
}

TEST(StyleFile, STY002_DamagedFilesAreRefusedByName) {
  std::vector<std::uint8_t> buf(kMaxStyleFileBytes);
  std::size_t n = 0;
  ASSERT_EQ(encode_style_file(sample(), buf.data(), buf.size(), n), StyleFileStatus::kOk);
  StyleFile g;
  auto bad = buf;
  bad[40] ^= 1;
  EXPECT_EQ(decode_style_file(bad.data(), n, g), StyleFileStatus::kBadCrc);
  bad = buf;
  rt::put_u16(bad.data() + 8, kStyleFileVersion + 1);
  EXPECT_EQ(decode_style_file(bad.data(), n, g), StyleFileStatus::kVersionMismatch);
  bad = buf;
  rt::put_u16(bad.data() + 8, 1);  // version 1: 128-byte segments, no framing or initial action
  EXPECT_EQ(decode_style_file(bad.data(), n, g), StyleFileStatus::kVersionMismatch);
  bad = buf;
  bad[0] = 'X';
  EXPECT_EQ(decode_style_file(bad.data(), n, g), StyleFileStatus::kBadMagic);
  EXPECT_EQ(decode_style_file(buf.data(), n - 1, g), StyleFileStatus::kTooShort);
  EXPECT_EQ(decode_style_file(buf.data(), 5, g), StyleFileStatus::kTooShort);
  // An impossible value with a valid CRC (a writer bug, or a crafted file).
  bad = buf;
  bad[kStyleFileHeaderBytes] = 9;
  rt::put_u32(bad.data() + n - 4, rt::crc32(bad.data(), n - 4));
  EXPECT_EQ(decode_style_file(bad.data(), n, g), StyleFileStatus::kBadValue);
}

TEST(StyleFile, STY003_TheWriterRefusesNonsense) {
  std::vector<std::uint8_t> buf(kMaxStyleFileBytes);
  std::size_t n = 0;
  StyleFile f = sample();
  f.segments[0].duration_s = NAN;
  EXPECT_EQ(encode_style_file(f, buf.data(), buf.size(), n), StyleFileStatus::kBadValue);
  f = sample();
  f.n_segments = 0;
  EXPECT_EQ(encode_style_file(f, buf.data(), buf.size(), n), StyleFileStatus::kBadSegmentCount);
  EXPECT_EQ(encode_style_file(sample(), buf.data(), 10, n), StyleFileStatus::kBufferTooSmall);
  f = sample();
  f.segments[1].framing_s = 1.5f;  // the subject cannot be taller than the image
  EXPECT_EQ(encode_style_file(f, buf.data(), buf.size(), n), StyleFileStatus::kBadValue);
  f = sample();
  f.segments[1].initial_action[2] = INFINITY;
  EXPECT_EQ(encode_style_file(f, buf.data(), buf.size(), n), StyleFileStatus::kBadValue);
  f = sample();
  f.segments[1].initial_action[4] = 3.0f;  // a direction longer than 1.5
  EXPECT_EQ(encode_style_file(f, buf.data(), buf.size(), n), StyleFileStatus::kBadValue);
  f = sample();
  f.segments[0].framing_range[0] = 0.5f;  // a range whose low end is above its high end
  EXPECT_EQ(encode_style_file(f, buf.data(), buf.size(), n), StyleFileStatus::kBadValue);
  f = sample();
  f.segments[0].start_orient[0] = NAN;
  EXPECT_EQ(encode_style_file(f, buf.data(), buf.size(), n), StyleFileStatus::kBadValue);
}

}  // namespace
}  // namespace imitfilm::film
