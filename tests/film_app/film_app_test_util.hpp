#pragma once
// Shared helpers of the film app tests: a valid style file and a valid configuration.
#include <cstdint>
#include <cstring>

#include "film/app/film_config.hpp"
#include "film/style/style_file.hpp"

namespace imitfilm::film::app::testing {

// A style file of `n_segments` segments (each 10 s of style `i % 5`), made with `model_digest`.
inline StyleFileStatus make_style_file(std::uint64_t model_digest, std::size_t n_segments, std::uint8_t* out,
                                       std::size_t capacity, std::size_t& size) {
  static StyleFile f;  // ~3 KiB: off the stack
  f = StyleFile{};
  f.model_digest = model_digest;
  f.n_segments = n_segments;
  for (std::size_t i = 0; i < n_segments && i < kMaxSegments; ++i) {
    StyleSegment& s = f.segments[i];
    s.style = static_cast<std::uint8_t>(i % 5);
    s.start_s = static_cast<float>(10 * i);
    s.duration_s = 10.0f;
    s.probability[s.style] = 0.9f;
    s.probability[(s.style + 1) % 5] = 0.1f;
    for (std::size_t k = 0; k < kStyleFeatureDim; ++k) s.v[k] = static_cast<std::int8_t>(static_cast<int>(k * 7 + i) % 200 - 100);
    s.framing_s = 0.3f;
    s.has_initial_action = (i % 2) == 0;
    if (s.has_initial_action) {
      const float a[7] = {0.0f, 0.0f, 0.2f, 0.6f, 0.8f, 0.0f, 0.3f};
      std::memcpy(s.initial_action, a, sizeof a);
    }
    s.start_orient[0] = 0.0f;
    s.start_orient[1] = 1.0f;
  }
  return encode_style_file(f, out, capacity, size);
}

// A valid configuration whose style file carries `model_digest`; every float field is chosen so
// that it is exact in f32 except where a test wants otherwise.
inline bool make_config(FilmConfig& c, std::uint64_t model_digest, std::size_t n_segments = 2) {
  c = FilmConfig{};
  c.intrinsics = Intrinsics{373.25, 372.5, 320.5, 240.25, 640, 480};
  c.subject_height_m = 1.75;
  c.has_first_box = true;
  c.first_box = PixelBox{320.0f, 240.0f, 40.0f, 120.0f};
  c.framing_gain = 0.5;
  c.framing_dead_band_rad = 0.125;
  c.inject_task = 5;
  c.inject_every = 7;
  c.inject_cost_us = 1234;
  std::size_t n = 0;
  if (make_style_file(model_digest, n_segments, c.style_file, sizeof c.style_file, n) != StyleFileStatus::kOk) return false;
  c.style_file_size = n;
  return true;
}

}  // namespace imitfilm::film::app::testing
