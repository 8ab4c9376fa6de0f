// IMT-061: a mixed demo's later segment starts from its own shot, not from the hand-over from the
// shot before: its initial action and start viewpoint are read from the snippet 16 frames (4 s) after
// its first (tools/imitation/style_extract.cpp, kLaterSegmentShotDelayFrames). IMT-104: the
// segmentation in use (--cut-penalty, --least-p).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "models/features/extract.hpp"
#include "sim/dataset/clip.hpp"
#include "sim/dataset/clip_writer.hpp"
#include "tests/imitation/flight_fixture.hpp"
#include "tools/imitation/style_extract.hpp"

namespace imitfilm::imitation {
namespace {

// The angle of the subject's mean orientation (sin, cos; features 4 and 5) over the 8 frames from
// `first` where it is seen; NaN where it never is.
double mean_orientation(const models::features::ClipFeatures& c, std::size_t first) {
  double os = 0.0, oc = 0.0;
  for (std::size_t fr = first; fr < first + 8 && fr < static_cast<std::size_t>(c.frames); ++fr) {
    if (c.fg[fr * 6 + 3] <= 0.0f) continue;
    os += c.fg[fr * 6 + 4];
    oc += c.fg[fr * 6 + 5];
  }
  return os * os + oc * oc > 1e-12 ? std::atan2(os, oc) : std::nan("");
}

// The closed loop's first mixed demo (seed 500, 36 s: fly-by, then orbiting), rendered into `dir`
// with exact frames; its features.
models::features::ClipFeatures closed_loop_mixed_demo(const std::string& dir) {
  sim::ClipSpec spec;  // no style: mixed
  spec.seed = 500;
  spec.duration_s = 36.0;
  const std::string video = dir + "/demo.avi";
  sim::ClipWriteOptions options;
  options.luma = sim::LumaFormat::kY8;
  sim::Clip clip(spec);
  sim::write_clip(clip, video, options);
  return models::features::extract_clip(sim::clip_files_for(video, sim::LumaFormat::kY8).labels);
}

TEST(StyleExtract, IMT061_LaterSegmentsStartFromTheNewShotsAction) {
  const std::string dir = testing::make_temp_dir("style_extract");
  ASSERT_FALSE(dir.empty());
  const models::features::ClipFeatures c = closed_loop_mixed_demo(dir);
  const StyleExtraction ex = classify_features(c.fg, c.bg, c.frames, 4.0, true, &c.action);
  const film::StyleFile& f = ex.file;
  ASSERT_GE(f.n_segments, 2u) << "the demo is read as one style; the test needs a cut";
  const auto action_at = [&](std::size_t frame, int k) { return c.action[frame * 7 + static_cast<std::size_t>(k)]; };
  const auto first_snippet = [&](std::size_t i) {  // the snippet nearest the segment's start frame
    return (static_cast<std::size_t>(std::lround(f.segments[i].start_s * 4.0)) + 2) / 4;
  };
  // The first segment: the action at the end of its first snippet (frame 7).
  ASSERT_TRUE(f.segments[0].has_initial_action);
  for (int k = 0; k < 7; ++k) EXPECT_FLOAT_EQ(f.segments[0].initial_action[k], action_at(7, k)) << k;
  // Each later one: from the snippet 16 frames (4 s) on, within the segment.
  for (std::size_t i = 1; i < f.n_segments; ++i) {
    const std::size_t f0 = first_snippet(i) * 4;
    const std::size_t end = i + 1 < f.n_segments ? first_snippet(i + 1) * 4 : static_cast<std::size_t>(c.frames);
    ASSERT_GE(end, f0 + 8) << i;
    const std::size_t shot_f0 = std::min(f0 + 16, end - 8);
    ASSERT_TRUE(f.segments[i].has_initial_action) << i;
    double moved = 0.0;
    for (int k = 0; k < 7; ++k) {
      EXPECT_FLOAT_EQ(f.segments[i].initial_action[k], action_at(shot_f0 + 7, k)) << "segment " << i << ", value " << k;
      moved += std::fabs(action_at(shot_f0 + 7, k) - action_at(f0 + 7, k));
    }
    // The hand-over's action and the new shot's differ here (else this test could not tell them apart).
    EXPECT_GT(moved, 0.05) << "segment " << i;
    // The start viewpoint: the subject's mean orientation over that snippet's frames where it is
    // seen; over the hand-over's snippet it differs.
    const double shot_angle = mean_orientation(c, shot_f0), hand_over_angle = mean_orientation(c, f0);
    ASSERT_TRUE(std::isfinite(shot_angle)) << "segment " << i;
    EXPECT_NEAR(std::atan2(f.segments[i].start_orient[0], f.segments[i].start_orient[1]), shot_angle, 1e-4) << i;
    EXPECT_GT(std::fabs(std::remainder(shot_angle - hand_over_angle, 2.0 * M_PI)), 0.02) << "segment " << i;
  }
  testing::remove_tree(dir);
}

// IMT-104: the segmentation in use (--cut-penalty, --least-p): a penalty no cut can pay leaves the
// mixed demo whole, the shipped one cuts it; bad values are refused and change nothing.
TEST(StyleExtract, IMT104_TheCutPenaltyInUseDecidesTheCuts) {
  const std::string dir = testing::make_temp_dir("segmentation_choice");
  ASSERT_FALSE(dir.empty());
  const models::features::ClipFeatures c = closed_loop_mixed_demo(dir);
  const ChangePointParams shipped = segmentation_in_use();
  EXPECT_EQ(shipped.cut_penalty, ChangePointParams{}.cut_penalty);
  EXPECT_GE(classify_features(c.fg, c.bg, c.frames, 4.0, true, &c.action).file.n_segments, 2u);
  std::string error;
  ASSERT_TRUE(choose_segmentation(1000.0, shipped.min_probability, error)) << error;
  EXPECT_EQ(segmentation_in_use().cut_penalty, 1000.0);
  EXPECT_EQ(segmentation_in_use().min_probability, shipped.min_probability);
  EXPECT_EQ(classify_features(c.fg, c.bg, c.frames, 4.0, true, &c.action).file.n_segments, 1u);
  for (const double bad : {-1.0, 1000.5, std::nan("")}) {
    EXPECT_FALSE(choose_segmentation(bad, 0.6, error)) << bad;
    EXPECT_NE(error.find("--cut-penalty"), std::string::npos) << error;
  }
  for (const double bad : {-0.1, 1.5, std::nan("")}) {
    EXPECT_FALSE(choose_segmentation(3.0, bad, error)) << bad;
    EXPECT_NE(error.find("--least-p"), std::string::npos) << error;
  }
  EXPECT_EQ(segmentation_in_use().cut_penalty, 1000.0) << "a refused value changed the choice";
  EXPECT_EQ(segmentation_in_use().min_probability, shipped.min_probability);
  ASSERT_TRUE(choose_segmentation(1000.0, 0.7, error)) << error;
  EXPECT_EQ(segmentation_in_use().min_probability, 0.7);
  use_segmentation(shipped);  // later tests in this binary cut with the shipped values
  EXPECT_GE(classify_features(c.fg, c.bg, c.frames, 4.0, true, &c.action).file.n_segments, 2u);
  testing::remove_tree(dir);
}

}  // namespace
}  // namespace imitfilm::imitation
