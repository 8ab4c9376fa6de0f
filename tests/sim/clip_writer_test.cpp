// Clip files (sim/dataset, DS-003..DS-005): video readable by OpenCV at 4 fps, exact luma, labels
// that round-trip, nothing complete-looking after a failure.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/videoio.hpp>

#include "sim/dataset/clip_writer.hpp"
#include "sim/dataset/dataset_writer.hpp"
#include "sim/groundtruth/labels_io.hpp"

using namespace imitfilm::sim;
namespace fs = std::filesystem;

namespace {
fs::path scratch(const char* name) {
  const fs::path p = fs::temp_directory_path() / ("imitfilm_sim_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}
ClipSpec small_spec(std::optional<Style> style, double duration = 3.0) {
  ClipSpec s;
  s.style = style;
  s.seed = 4;
  s.duration_s = duration;
  s.scene.ground_size_px = 512;
  return s;
}
}  // namespace

// DS-003: the .avi reads back with OpenCV (frame count, size, 4 fps); the .y8 holds the exact frames;
// the labels round-trip through read_labels.
TEST(SimClipWriter, FilesReadBack) {
  const fs::path dir = scratch("clip");
  Clip clip(small_spec(std::nullopt, 12.0));
  const std::string video = (dir / "c.avi").string();
  const ClipWriteStats st = write_clip(clip, video);
  ASSERT_EQ(st.frames, 48);
  cv::VideoCapture cap(video);
  ASSERT_TRUE(cap.isOpened());
  EXPECT_NEAR(cap.get(cv::CAP_PROP_FPS), 4.0, 1e-6);
  int n = 0;
  cv::Mat f;
  while (cap.read(f)) {
    EXPECT_EQ(f.cols, 640);
    EXPECT_EQ(f.rows, 480);
    ++n;
  }
  EXPECT_EQ(n, 48);
  EXPECT_EQ(fs::file_size(dir / "c.y8"), 48u * 640u * 480u);
  // Frame 10 of the luma file equals a fresh render.
  std::ifstream y8(dir / "c.y8", std::ios::binary);
  y8.seekg(10 * 640 * 480);
  cv::Mat stored(480, 640, CV_8UC1), fresh;
  y8.read(reinterpret_cast<char*>(stored.data), 640 * 480);
  clip.render(10, fresh);
  EXPECT_EQ(cv::countNonZero(stored != fresh), 0);

  const ClipLabels l = read_labels((dir / "c.json").string());
  EXPECT_EQ(l.style_name, "mixed");
  EXPECT_EQ(l.frames.size(), 48u);
  EXPECT_EQ(l.digest, st.digest);
  ASSERT_GE(l.segments.size(), 2u);
  EXPECT_EQ(l.segments.front().first_frame, 0);
  EXPECT_EQ(l.segments.back().last_frame, 47);
  const FrameTruth t = clip.truth(20);
  EXPECT_NEAR(l.frames[20].action_s, t.action_s, 1e-8);
  EXPECT_NEAR(l.frames[20].action_w_rad_s.z(), t.action_w_rad_s.z(), 1e-8);
  EXPECT_NEAR(l.frames[20].camera.position_m.x(), t.camera.position_m.x(), 1e-6);
  EXPECT_EQ(l.frames[20].style, t.style);
  // No temporary files are left.
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_NE(e.path().filename().string()[0], '.');
  fs::remove_all(dir.parent_path());
}

// DS-007: a later shot starts at the hand-over from its lead-in: frame 0 is at the lead-in's end, the
// camera there is where the mixed trajectory puts it (not the style's own start), every frame is of
// the clip's style, and its labels hold that one segment. A lead-in of the clip's own style, or on a
// mixed clip, is refused.
TEST(SimClipWriter, ALaterShotStartsAtItsHandOver) {
  const fs::path dir = scratch("later");
  ClipSpec spec = small_spec(Style::kFollow, 6.0);
  const Clip own(spec);
  spec.lead_in = Style::kFlyBy;
  spec.lead_in_s = 8.0;
  Clip later(spec);
  ASSERT_EQ(later.frame_count(), 24);
  EXPECT_DOUBLE_EQ(later.frame_time_s(0), 8.0);
  const FrameTruth t0 = later.truth(0);
  EXPECT_DOUBLE_EQ(t0.t_s, 8.0);
  EXPECT_GT((t0.camera.position_m - own.truth(0).camera.position_m).norm(), 0.5);
  for (int i = 0; i < later.frame_count(); ++i) EXPECT_EQ(later.truth(i).style, Style::kFollow) << "frame " << i;
  write_clip(later, (dir / "l.avi").string());
  const ClipLabels l = read_labels((dir / "l.json").string());
  ASSERT_EQ(l.segments.size(), 1u);
  EXPECT_EQ(l.segments[0].style, Style::kFollow);
  EXPECT_EQ(l.segments[0].first_frame, 0);
  EXPECT_EQ(l.segments[0].last_frame, 23);
  spec.lead_in = Style::kFollow;
  EXPECT_THROW(Clip{spec}, std::invalid_argument);
  ClipSpec mixed = small_spec(std::nullopt, 6.0);
  mixed.lead_in = Style::kFlyBy;
  mixed.lead_in_s = 8.0;
  EXPECT_THROW(Clip{mixed}, std::invalid_argument);
  fs::remove_all(dir.parent_path());
}

// DS-004: a failed write leaves no labels file (the mark of a complete clip) and no stale one.
TEST(SimClipWriter, FailureLeavesNothingComplete) {
  const fs::path dir = scratch("fail");
  Clip clip(small_spec(Style::kFollow));
  { std::ofstream(dir / "x.json") << "{\"stale\":1}"; }
  // The video name is a folder: the writer cannot create its file.
  fs::create_directories(dir / "x.part.avi");
  fs::create_directories(dir / ".x.part.avi");
  EXPECT_THROW(write_clip(clip, (dir / "x.avi").string()), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "x.json"));
  EXPECT_FALSE(fs::exists(dir / "x.y8"));
  fs::remove_all(dir.parent_path());
}

// DS-005: an unwritable dataset folder is refused before anything is written.
TEST(SimClipWriter, UnwritableDatasetFolder) {
  const fs::path dir = scratch("ro");
  { std::ofstream(dir / "file") << "x"; }
  DatasetOptions o;
  EXPECT_THROW(write_dataset((dir / "file" / "sub").string(), o), std::runtime_error);
  fs::remove_all(dir.parent_path());
}
