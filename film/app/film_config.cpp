#include "film/app/film_config.hpp"

#include <cstring>

#include "film/geometry.hpp"
#include "hal/dji/wire.hpp"

namespace imitfilm::film::app {

namespace {
constexpr std::uint8_t kMagic[4] = {'I', 'M', 'F', 'A'};
using hal::dji::wire::get_f32;
using hal::dji::wire::get_u16;
using hal::dji::wire::get_u32;
using hal::dji::wire::get_u8;
using hal::dji::wire::put_f32;
using hal::dji::wire::put_u16;
using hal::dji::wire::put_u32;
using hal::dji::wire::put_u8;

bool positive_finite(double v) { return finite(v) && v > 0.0; }
}  // namespace

const char* to_string(FilmConfigStatus s) {
  switch (s) {
    case FilmConfigStatus::kOk: return "ok";
    case FilmConfigStatus::kTooShort: return "film configuration is truncated";
    case FilmConfigStatus::kBadMagic: return "not a film configuration (bad magic)";
    case FilmConfigStatus::kVersionMismatch: return "film configuration of another format version";
    case FilmConfigStatus::kBadStyleFile: return "the configuration's style file was refused";
    case FilmConfigStatus::kBadValue: return "the film configuration holds an impossible value";
    case FilmConfigStatus::kBufferTooSmall: return "buffer too small for the film configuration";
  }
  return "unknown";
}

FilmConfigStatus validate(const FilmConfig& c, StyleFileStatus* style_status) {
  const Intrinsics& k = c.intrinsics;
  if (!positive_finite(k.fx_px) || !positive_finite(k.fy_px) || !finite(k.cx_px) || !finite(k.cy_px) ||
      k.width_px != 640 || k.height_px != 480) {
    return FilmConfigStatus::kBadValue;
  }
  if (!(c.subject_height_m >= 1.0 && c.subject_height_m <= 2.5)) return FilmConfigStatus::kBadValue;
  if (c.action_override_count > kMaxSegments) return FilmConfigStatus::kBadValue;
  if (!(c.framing_gain >= 0.0 && c.framing_gain <= 1.0)) return FilmConfigStatus::kBadValue;
  if (!(c.framing_dead_band_rad >= 0.0 && c.framing_dead_band_rad <= 1.0)) return FilmConfigStatus::kBadValue;
  if (c.has_first_box) {
    const PixelBox& b = c.first_box;
    if (!(b.w >= 4.0f && b.h >= 4.0f && b.w <= 640.0f && b.h <= 480.0f && b.cx >= 0.0f && b.cy >= 0.0f &&
          b.cx <= 640.0f && b.cy <= 480.0f)) {
      return FilmConfigStatus::kBadValue;
    }
  }
  static StyleFile decoded;  // ~2 KiB: kept off the stack (this runs at init, never in the loop)
  const StyleFileStatus st = decode_style_file(c.style_file, c.style_file_size, decoded);
  if (style_status != nullptr) *style_status = st;
  if (st != StyleFileStatus::kOk) return FilmConfigStatus::kBadStyleFile;
  return FilmConfigStatus::kOk;
}

FilmConfigStatus encode_film_config(const FilmConfig& c, std::uint8_t* out, std::size_t capacity, std::size_t& size) {
  const FilmConfigStatus v = validate(c);
  if (v != FilmConfigStatus::kOk) return v;
  const std::size_t k = c.action_override_count;
  const std::size_t n = kFilmConfigHeaderBytes + c.style_file_size + (k > 0 ? 1 + 4 * k : 0);
  if (capacity < n) return FilmConfigStatus::kBufferTooSmall;
  std::memcpy(out, kMagic, 4);
  put_u16(out + 4, k > 0 ? kFilmConfigVersionWithOverride : kFilmConfigVersion);
  put_u16(out + 6, static_cast<std::uint16_t>(c.style_file_size));
  put_f32(out + 8, static_cast<float>(c.intrinsics.fx_px));
  put_f32(out + 12, static_cast<float>(c.intrinsics.fy_px));
  put_f32(out + 16, static_cast<float>(c.intrinsics.cx_px));
  put_f32(out + 20, static_cast<float>(c.intrinsics.cy_px));
  put_f32(out + 24, static_cast<float>(c.subject_height_m));
  put_u8(out + 28, c.has_first_box ? 1 : 0);
  put_f32(out + 29, c.first_box.cx);
  put_f32(out + 33, c.first_box.cy);
  put_f32(out + 37, c.first_box.w);
  put_f32(out + 41, c.first_box.h);
  put_f32(out + 45, static_cast<float>(c.framing_gain));
  put_f32(out + 49, static_cast<float>(c.framing_dead_band_rad));
  put_u32(out + 53, c.inject_task);
  put_u32(out + 57, c.inject_every);
  put_u32(out + 61, c.inject_cost_us);
  std::memcpy(out + kFilmConfigHeaderBytes, c.style_file, c.style_file_size);
  if (k > 0) {
    std::uint8_t* o = out + kFilmConfigHeaderBytes + c.style_file_size;
    put_u8(o, static_cast<std::uint8_t>(k));
    for (std::size_t i = 0; i < k; ++i) put_u32(o + 1 + 4 * i, c.action_override_crc[i]);
  }
  size = n;
  return FilmConfigStatus::kOk;
}

FilmConfigStatus decode_film_config(const std::uint8_t* data, std::size_t size, FilmConfig& c) {
  if (data == nullptr || size < kFilmConfigHeaderBytes) return FilmConfigStatus::kTooShort;
  if (std::memcmp(data, kMagic, 4) != 0) return FilmConfigStatus::kBadMagic;
  const std::uint16_t version = get_u16(data + 4);
  if (version != kFilmConfigVersion && version != kFilmConfigVersionWithOverride) {
    return FilmConfigStatus::kVersionMismatch;
  }
  const std::size_t n_style = get_u16(data + 6);
  if (n_style == 0 || n_style > kMaxStyleFileBytes) return FilmConfigStatus::kBadStyleFile;
  std::size_t n_override = 0;
  if (version == kFilmConfigVersionWithOverride) {
    if (size < kFilmConfigHeaderBytes + n_style + 1) return FilmConfigStatus::kTooShort;
    n_override = get_u8(data + kFilmConfigHeaderBytes + n_style);
    if (n_override == 0 || n_override > kMaxSegments) return FilmConfigStatus::kBadValue;
  }
  if (size != kFilmConfigHeaderBytes + n_style + (n_override > 0 ? 1 + 4 * n_override : 0)) {
    return FilmConfigStatus::kTooShort;
  }
  static FilmConfig d;  // large (the style file): static, init only
  d = FilmConfig{};
  d.intrinsics.fx_px = get_f32(data + 8);
  d.intrinsics.fy_px = get_f32(data + 12);
  d.intrinsics.cx_px = get_f32(data + 16);
  d.intrinsics.cy_px = get_f32(data + 20);
  d.subject_height_m = get_f32(data + 24);
  const std::uint8_t has_box = get_u8(data + 28);
  if (has_box > 1) return FilmConfigStatus::kBadValue;
  d.has_first_box = has_box == 1;
  d.first_box = PixelBox{get_f32(data + 29), get_f32(data + 33), get_f32(data + 37), get_f32(data + 41)};
  d.framing_gain = get_f32(data + 45);
  d.framing_dead_band_rad = get_f32(data + 49);
  d.inject_task = get_u32(data + 53);
  d.inject_every = get_u32(data + 57);
  d.inject_cost_us = get_u32(data + 61);
  std::memcpy(d.style_file, data + kFilmConfigHeaderBytes, n_style);
  d.style_file_size = n_style;
  d.action_override_count = n_override;
  for (std::size_t i = 0; i < n_override; ++i) {
    d.action_override_crc[i] = get_u32(data + kFilmConfigHeaderBytes + n_style + 1 + 4 * i);
  }
  const FilmConfigStatus v = validate(d);
  if (v != FilmConfigStatus::kOk) return v;
  c = d;
  return FilmConfigStatus::kOk;
}

}  // namespace imitfilm::film::app
