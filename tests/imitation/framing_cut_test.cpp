// IMT-055..IMT-058, IMT-060: moving a rough cut to where the framing changes (tools/imitation/framing_cut.hpp),
// on synthetic foreground features whose change frame is known by construction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "tools/imitation/framing_cut.hpp"

namespace imitfilm::imitation {
namespace {

constexpr std::size_t kFrames = 144;  // a 36 s mixed demo at 4 fps

// Frames x 6: the subject at (x0, y0) before `change` and (x1, y1) after, blended linearly over
// `blend` frames centred on it (the simulator blends two shots over 2 s or more), with a small
// deterministic wobble so no two frames are alike.
std::vector<float> framing(std::size_t change, double x0, double y0, double x1, double y1, std::size_t blend = 8) {
  std::vector<float> fg(kFrames * 6, 0.0f);
  for (std::size_t f = 0; f < kFrames; ++f) {
    const double t = (static_cast<double>(f) - static_cast<double>(change)) / static_cast<double>(blend) + 0.5;
    const double w = std::clamp(t, 0.0, 1.0);
    const double wobble = 0.02 * std::sin(1.7 * static_cast<double>(f));
    fg[f * 6 + 0] = static_cast<float>((1 - w) * x0 + w * x1 + wobble);
    fg[f * 6 + 1] = static_cast<float>((1 - w) * y0 + w * y1 - wobble);
    fg[f * 6 + 2] = 0.05f;
    fg[f * 6 + 3] = 0.2f;
    fg[f * 6 + 5] = 1.0f;
  }
  return fg;
}

TEST(FramingCut, IMT055_RoughCutMovesToTheFramingChange) {
  const auto fg = framing(50, 0.3, 0.5, 0.7, 0.4);
  // The segmentation's cut 2 s late, 2 s early, and exact: each lands on the blend's centre.
  for (std::size_t rough : {58u, 42u, 50u}) {
    const std::size_t cut = refine_cut_by_framing(fg, kFrames, rough, 8, kFrames - 9);
    EXPECT_NEAR(static_cast<double>(cut), 50.0, 1.0) << "rough cut " << rough;
  }
  // A change in y alone is found as well (x and y are scaled alike).
  const auto fy = framing(90, 0.5, 0.3, 0.5, 0.6);
  EXPECT_NEAR(static_cast<double>(refine_cut_by_framing(fy, kFrames, 80, 8, kFrames - 9)), 90.0, 1.0);
}

TEST(FramingCut, IMT056_NeverMovesFartherThanAllowedNorOutOfItsRange) {
  const auto fg = framing(80, 0.3, 0.5, 0.7, 0.4);
  // The change lies 30 frames from the rough cut, past the 12-frame search: the cut stays in reach.
  const std::size_t cut = refine_cut_by_framing(fg, kFrames, 50, 8, kFrames - 9);
  EXPECT_GE(cut, 38u);
  EXPECT_LE(cut, 62u);
  // Ranges that end before the change or start after it: the cut stays inside them and in reach.
  const std::size_t early = refine_cut_by_framing(fg, kFrames, 72, 40, 76);
  EXPECT_GE(early, 60u);
  EXPECT_LE(early, 76u);
  const std::size_t late = refine_cut_by_framing(fg, kFrames, 88, 85, 120);
  EXPECT_GE(late, 86u);
  EXPECT_LE(late, 100u);
  // Off: the cut as it was.
  FramingCutParams off;
  off.search_frames = 0;
  EXPECT_EQ(refine_cut_by_framing(fg, kFrames, 70, 8, kFrames - 9, off), 70u);
}

TEST(FramingCut, IMT057_ASubjectLeavingThePictureIsAChangeOfFraming) {
  // Framed steadily, then lost (the features hold 0 for a lost subject) from frame 100 on, as when a
  // fly-through passes over the subject.
  auto fg = framing(0, 0.5, 0.5, 0.5, 0.5);
  for (std::size_t f = 100; f < kFrames; ++f) {
    for (std::size_t k = 0; k < 4; ++k) fg[f * 6 + k] = 0.0f;
  }
  EXPECT_EQ(refine_cut_by_framing(fg, kFrames, 92, 8, kFrames - 9), 100u);
}

TEST(FramingCut, IMT058_BadInputThrows) {
  const auto fg = framing(50, 0.3, 0.5, 0.7, 0.4);
  EXPECT_THROW(refine_cut_by_framing(fg, kFrames + 1, 50, 8, 100), std::invalid_argument);  // too few features
  EXPECT_THROW(refine_cut_by_framing(fg, kFrames, 50, 60, 60), std::invalid_argument);      // empty range
  EXPECT_THROW(refine_cut_by_framing(fg, kFrames, 50, 8, kFrames), std::invalid_argument);  // past the end
}

// The score the segmentation's cut bonus reads: largest at the blend's centre, near 0 far from any
// change, 0 at frame 0 (no window before it) and past the end; too few features throw.
TEST(FramingCut, IMT060_ChangeScorePeaksWhereTheFramingChanges) {
  const auto fg = framing(50, 0.3, 0.5, 0.7, 0.4);
  const std::vector<double> s = framing_change_scores(fg, kFrames, {50, 30, 40, 60, 70, 110, 0, kFrames});
  ASSERT_EQ(s.size(), 8u);
  EXPECT_GT(s[0], 50.0);  // past the segmentation's threshold
  for (std::size_t k = 1; k <= 4; ++k) EXPECT_LT(s[k], s[0]) << k;
  EXPECT_LT(s[5], 1.0);
  EXPECT_EQ(s[6], 0.0);
  EXPECT_EQ(s[7], 0.0);
  EXPECT_THROW(framing_change_scores(fg, kFrames + 1, {50}), std::invalid_argument);
}

}  // namespace
}  // namespace imitfilm::imitation
