#pragma once
// The style file (`imitfilm style --out FILE.style`, read by `imitfilm imitate` and
// `imitfilm-flight --style`): the demo's single-style segments in order, each with its style feature
// v (96 int8 values in the style network's scale), its duration and class probabilities, and the
// digest of the model that computed them. Little-endian, versioned, CRC-32 over everything before
// the CRC. A file of another version, with a bad CRC, truncated or with impossible values is refused
// with a Status that says which.
//
//   0  u8[8]  magic "IMSTYLE1"
//   8  u16    format version (kStyleFileVersion)
//  10  u16    segment count (1..kMaxSegments)
//  12  u64    model digest (models/nets style_models_digest: the encoders and style network that
//             computed the features, with their training-data digest)
//  20  per segment (kSegmentBytes = 176): u8 style (0..4), u8 flags (bit 0: initial action known),
//      u8 reserved[2], f32 start_s, f32 duration_s, f32 probability[5], i8 v[96], f32 framing_s (the
//      demo's median subject height / image height, 0 when unknown), f32 initial_action[7] (the demo
//      camera's action a = (w, v, s) at the segment's first snippet, when known: see README),
//      f32 start_orient[2] (sin, cos of the subject's orientation relative to the camera over the
//      segment's first snippet: how the demo starts framing the subject; (0, 0) when unknown),
//      f32 framing_range[2] (10th and 90th percentile of the demo's on-screen subject height over the
//      segment: the range of distances its style uses; (0, 0) when unknown)
// Version 1 (128-byte segments without framing and initial action) is refused: make the file again.
//  end u32    CRC-32 of all bytes before it

#include <cstddef>
#include <cstdint>

namespace imitfilm::film {

inline constexpr std::uint16_t kStyleFileVersion = 2;
inline constexpr std::size_t kMaxSegments = 16;
inline constexpr std::size_t kStyleFeatureDim = 96;
inline constexpr std::size_t kStyleFileHeaderBytes = 20;
inline constexpr std::size_t kSegmentBytes = 176;
inline constexpr std::size_t kMaxStyleFileBytes = kStyleFileHeaderBytes + kMaxSegments * kSegmentBytes + 4;

struct StyleSegment {
  std::uint8_t style = 0;  // film::Style
  float start_s = 0.0f;
  float duration_s = 0.0f;
  float probability[5] = {};
  std::int8_t v[kStyleFeatureDim] = {};
  float framing_s = 0.0f;              // 0..1; 0: unknown
  bool has_initial_action = false;
  float initial_action[7] = {};        // w (rad/s, heading frame), v (direction), s
  float start_orient[2] = {};          // (sin, cos) of phi at the segment's start; (0, 0): unknown
  float framing_range[2] = {};         // 10th / 90th percentile of the subject's height / image height
};

struct StyleFile {
  std::uint64_t model_digest = 0;
  std::size_t n_segments = 0;
  StyleSegment segments[kMaxSegments];
};

enum class StyleFileStatus : std::uint8_t {
  kOk,
  kTooShort,
  kBadMagic,
  kVersionMismatch,
  kBadCrc,
  kBadSegmentCount,
  kBadValue,        // a style outside 0..4, a negative or non-finite time, a probability or framing outside
                    // 0..1, an initial action that is not finite or out of range (|w| > 10 rad/s, |v| > 1.5)
  kBufferTooSmall,
};
const char* to_string(StyleFileStatus s);

// Writes the file into `out` (at least kMaxStyleFileBytes); `size` gets its length.
StyleFileStatus encode_style_file(const StyleFile& f, std::uint8_t* out, std::size_t capacity, std::size_t& size);
// Checks everything before accepting; `f` is untouched on failure.
StyleFileStatus decode_style_file(const std::uint8_t* data, std::size_t size, StyleFile& f);

}  // namespace imitfilm::film
