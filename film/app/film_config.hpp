#pragma once
// The filming app's configuration (film/app/README.md, FAPP-001): everything that, together with
// the logged inputs, determines every output of a flight. It travels in the flight log's config
// record, so `imitfilm replay` rebuilds the very same app from the log alone. Little-endian,
// versioned, checked field by field on the way in (a log is a file: never trusted).
//
//   0  u8[4]  magic "IMFA"
//   4  u16    version (kFilmConfigVersion)
//   6  u16    style file size n (1..film::kMaxStyleFileBytes)
//   8  f32 x4 intrinsics fx, fy, cx, cy (pixels, 640x480)
//  24  f32    subject height m
//  28  u8     has first box; f32 x4 first box cx, cy, w, h (pixels)
//  45  f32    framing gain (0..1), f32 framing dead band rad
//  53  u32    vision overrun injection: task index (0xFFFFFFFF none), every N jobs, cost us
//  65  u8[n]  the style file, exactly as `imitfilm style --out` wrote it (its own CRC inside)
// Version 2 only (a flight with substitute action networks, FilmApp::set_action_override):
//  65+n u8    k, the substitute networks flown (1..kMaxSegments)
//  66+n u32xk the CRC-32 of each one's blob, in order
// A flight with the shipped action network writes version 1, byte for byte as before version 2.

#include <cstddef>
#include <cstdint>

#include "film/motion/camera_model.hpp"
#include "film/perception/subject_tracker.hpp"
#include "film/style/style_file.hpp"

namespace imitfilm::film::app {

inline constexpr std::uint16_t kFilmConfigVersion = 1;
inline constexpr std::uint16_t kFilmConfigVersionWithOverride = 2;
inline constexpr std::size_t kFilmConfigHeaderBytes = 65;
inline constexpr std::size_t kMaxFilmConfigBytes = kFilmConfigHeaderBytes + kMaxStyleFileBytes + 1 + 4 * kMaxSegments;

struct FilmConfig {
  Intrinsics intrinsics{373.0, 373.0, 320.0, 240.0, 640, 480};
  double subject_height_m = 1.75;
  // The operator's first box; without one the first detector box starts the track.
  bool has_first_box = false;
  PixelBox first_box{};
  // Framing assist (film/app/README.md, "Framing"): the share of the subject's bearing error beyond
  // the dead band that the next waypoint's yaw and pitch correct, on top of the network's w.
  double framing_gain = 0.5;
  double framing_dead_band_rad = 0.10;
  // Test hook: extra virtual run time for one vision task, every N jobs (overrun injection).
  std::uint32_t inject_task = 0xFFFFFFFFu;
  std::uint32_t inject_every = 0;
  std::uint32_t inject_cost_us = 0;
  // The style file (decoded at configure time).
  std::uint8_t style_file[kMaxStyleFileBytes] = {};
  std::size_t style_file_size = 0;
  // The substitute action networks the flight flies, by the CRC-32 of their blobs (count 0: the
  // shipped network). FilmApp fills these in from its action override; a configuration that names
  // some (a replayed log's) flies only with those very blobs set (FAPP-052).
  std::size_t action_override_count = 0;
  std::uint32_t action_override_crc[kMaxSegments] = {};
};

enum class FilmConfigStatus : std::uint8_t {
  kOk,
  kTooShort,
  kBadMagic,
  kVersionMismatch,
  kBadStyleFile,    // the embedded style file was refused (decode_style_file says why)
  kBadValue,        // a non-finite or impossible number
  kBufferTooSmall,
};
const char* to_string(FilmConfigStatus s);

// Checks the values a flight cannot start with (non-finite or non-positive intrinsics, a subject
// height outside 1-2.5 m, a gain outside 0..1, a first box outside the image, a bad style file).
// `style_status` receives the style file's own status.
FilmConfigStatus validate(const FilmConfig& c, StyleFileStatus* style_status = nullptr);

FilmConfigStatus encode_film_config(const FilmConfig& c, std::uint8_t* out, std::size_t capacity, std::size_t& size);
// Decodes and validates; `c` is untouched on failure.
FilmConfigStatus decode_film_config(const std::uint8_t* data, std::size_t size, FilmConfig& c);

}  // namespace imitfilm::film::app
