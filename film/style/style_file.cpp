#include "film/style/style_file.hpp"

#include <cstring>

#include "rt/crc32.hpp"
#include "rt/log_format.hpp"

namespace imitfilm::film {

namespace {
constexpr std::uint8_t kMagic[8] = {'I', 'M', 'S', 'T', 'Y', 'L', 'E', '1'};
void put_f32(std::uint8_t* p, float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  rt::put_u32(p, u);
}
float get_f32(const std::uint8_t* p) {
  const std::uint32_t u = rt::get_u32(p);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}
bool finite_nonneg(float f) { return f == f && f >= 0.0f && f < 1e9f; }
}  // namespace

// The framing and the initial action: finite and within what a camera can do.
static bool valid_extras(const StyleSegment& s) {
  if (!(s.framing_s >= 0.0f && s.framing_s <= 1.0f)) return false;
  if (!(s.framing_range[0] >= 0.0f && s.framing_range[0] <= s.framing_range[1] && s.framing_range[1] <= 1.0f)) {
    return false;
  }
  for (float o : s.start_orient) {
    if (!(o >= -1.0f && o <= 1.0f)) return false;
  }
  for (int k = 0; k < 7; ++k) {
    const float a = s.initial_action[k];
    const float lim = k < 3 ? 10.0f : (k < 6 ? 1.5f : 1.0f);
    if (!(a >= -lim && a <= lim)) return false;
  }
  return true;
}

const char* to_string(StyleFileStatus s) {
  switch (s) {
    case StyleFileStatus::kOk: return "ok";
    case StyleFileStatus::kTooShort: return "style file is truncated";
    case StyleFileStatus::kBadMagic: return "not a style file (bad magic)";
    case StyleFileStatus::kVersionMismatch: return "style file of another format version";
    case StyleFileStatus::kBadCrc: return "style file is damaged (CRC mismatch)";
    case StyleFileStatus::kBadSegmentCount: return "style file has no segments or too many";
    case StyleFileStatus::kBadValue: return "style file holds an impossible value";
    case StyleFileStatus::kBufferTooSmall: return "buffer too small for the style file";
  }
  return "unknown";
}

StyleFileStatus encode_style_file(const StyleFile& f, std::uint8_t* out, std::size_t capacity, std::size_t& size) {
  if (f.n_segments == 0 || f.n_segments > kMaxSegments) return StyleFileStatus::kBadSegmentCount;
  const std::size_t n = kStyleFileHeaderBytes + f.n_segments * kSegmentBytes + 4;
  if (capacity < n) return StyleFileStatus::kBufferTooSmall;
  std::memset(out, 0, n);
  std::memcpy(out, kMagic, 8);
  rt::put_u16(out + 8, kStyleFileVersion);
  rt::put_u16(out + 10, static_cast<std::uint16_t>(f.n_segments));
  rt::put_u64(out + 12, f.model_digest);
  for (std::size_t i = 0; i < f.n_segments; ++i) {
    const StyleSegment& s = f.segments[i];
    std::uint8_t* p = out + kStyleFileHeaderBytes + i * kSegmentBytes;
    if (s.style > 4 || !finite_nonneg(s.start_s) || !finite_nonneg(s.duration_s)) return StyleFileStatus::kBadValue;
    p[0] = s.style;
    put_f32(p + 4, s.start_s);
    put_f32(p + 8, s.duration_s);
    for (int k = 0; k < 5; ++k) {
      if (!(s.probability[k] >= 0.0f && s.probability[k] <= 1.0f)) return StyleFileStatus::kBadValue;
      put_f32(p + 12 + 4 * k, s.probability[k]);
    }
    std::memcpy(p + 32, s.v, kStyleFeatureDim);
    if (!valid_extras(s)) return StyleFileStatus::kBadValue;
    p[1] = s.has_initial_action ? 1 : 0;
    put_f32(p + 128, s.framing_s);
    for (int k = 0; k < 7; ++k) put_f32(p + 132 + 4 * k, s.has_initial_action ? s.initial_action[k] : 0.0f);
    put_f32(p + 160, s.start_orient[0]);
    put_f32(p + 164, s.start_orient[1]);
    put_f32(p + 168, s.framing_range[0]);
    put_f32(p + 172, s.framing_range[1]);
  }
  rt::put_u32(out + n - 4, rt::crc32(out, n - 4));
  size = n;
  return StyleFileStatus::kOk;
}

StyleFileStatus decode_style_file(const std::uint8_t* data, std::size_t size, StyleFile& f) {
  if (data == nullptr || size < kStyleFileHeaderBytes + 4) return StyleFileStatus::kTooShort;
  if (std::memcmp(data, kMagic, 8) != 0) return StyleFileStatus::kBadMagic;
  if (rt::get_u16(data + 8) != kStyleFileVersion) return StyleFileStatus::kVersionMismatch;
  const std::size_t n_seg = rt::get_u16(data + 10);
  if (n_seg == 0 || n_seg > kMaxSegments) return StyleFileStatus::kBadSegmentCount;
  const std::size_t n = kStyleFileHeaderBytes + n_seg * kSegmentBytes + 4;
  if (size < n) return StyleFileStatus::kTooShort;
  if (rt::crc32(data, n - 4) != rt::get_u32(data + n - 4)) return StyleFileStatus::kBadCrc;
  StyleFile tmp;
  tmp.model_digest = rt::get_u64(data + 12);
  tmp.n_segments = n_seg;
  for (std::size_t i = 0; i < n_seg; ++i) {
    const std::uint8_t* p = data + kStyleFileHeaderBytes + i * kSegmentBytes;
    StyleSegment& s = tmp.segments[i];
    s.style = p[0];
    s.start_s = get_f32(p + 4);
    s.duration_s = get_f32(p + 8);
    if (s.style > 4 || !finite_nonneg(s.start_s) || !finite_nonneg(s.duration_s)) return StyleFileStatus::kBadValue;
    for (int k = 0; k < 5; ++k) {
      s.probability[k] = get_f32(p + 12 + 4 * k);
      if (!(s.probability[k] >= 0.0f && s.probability[k] <= 1.0f)) return StyleFileStatus::kBadValue;
    }
    std::memcpy(s.v, p + 32, kStyleFeatureDim);
    if (p[1] > 1) return StyleFileStatus::kBadValue;
    s.has_initial_action = p[1] == 1;
    s.framing_s = get_f32(p + 128);
    for (int k = 0; k < 7; ++k) s.initial_action[k] = get_f32(p + 132 + 4 * k);
    s.start_orient[0] = get_f32(p + 160);
    s.start_orient[1] = get_f32(p + 164);
    s.framing_range[0] = get_f32(p + 168);
    s.framing_range[1] = get_f32(p + 172);
    if (!valid_extras(s)) return StyleFileStatus::kBadValue;
  }
  f = tmp;
  return StyleFileStatus::kOk;
}

}  // namespace imitfilm::film
