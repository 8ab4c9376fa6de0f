// IMT-090..IMT-095: a demo video of another frame rate or picture size is read as the models see it
// (tools/imitation/demo_video.hpp): the frame nearest each quarter second, the centre 4:3 part
// scaled to 640x480, the first box mapped with it; and the videos it cannot read are refused with
// the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "sim/dataset/clip.hpp"
#include "sim/dataset/clip_writer.hpp"
#include "sim/groundtruth/labels_io.hpp"
#include "tests/imitation/flight_fixture.hpp"
#include "tools/imitation/demo_video.hpp"
#include "tools/imitation/style_extract.hpp"

namespace imitfilm::imitation {
namespace {

// Writes `frames` (grey) as an MJPG video at `fps`; each frame `repeat` times.
void write_video(const std::string& path, const std::vector<cv::Mat>& frames, double fps, int repeat = 1) {
  ASSERT_FALSE(frames.empty());
  cv::VideoWriter w(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, frames[0].size(), true);
  ASSERT_TRUE(w.isOpened()) << path;
  cv::Mat bgr;
  for (const cv::Mat& f : frames) {
    cv::cvtColor(f, bgr, cv::COLOR_GRAY2BGR);
    for (int r = 0; r < repeat; ++r) w.write(bgr);
  }
}

// Flat frames whose brightness tells their index: 40 + 4 i (JPEG keeps a flat picture within 1).
std::vector<cv::Mat> numbered_frames(int n, cv::Size size) {
  std::vector<cv::Mat> out;
  for (int i = 0; i < n; ++i) out.emplace_back(size, CV_8UC1, cv::Scalar(40 + 4 * i));
  return out;
}
int index_of(const cv::Mat& f) { return static_cast<int>(std::lround((cv::mean(f)[0] - 40.0) / 4.0)); }

class DemoVideoTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::make_temp_dir("demo_video"); }
  void TearDown() override { testing::remove_tree(dir_); }
  std::string dir_;
};

TEST_F(DemoVideoTest, IMT090_AVideoAtFourFpsAnd640x480IsReadAsItIs) {
  write_video(dir_ + "/v.avi", numbered_frames(12, cv::Size(640, 480)), 4.0);
  const DemoVideo v = read_demo_video(dir_ + "/v.avi");
  ASSERT_EQ(v.frames.size(), 12u);
  EXPECT_EQ(v.source_frames, 12);
  EXPECT_DOUBLE_EQ(v.source_fps, 4.0);
  EXPECT_EQ(v.crop_w, 640.0);
  EXPECT_EQ(v.crop_h, 480.0);
  for (int k = 0; k < 12; ++k) {
    EXPECT_EQ(index_of(v.frames[static_cast<std::size_t>(k)]), k);
    EXPECT_EQ(v.frames[static_cast<std::size_t>(k)].type(), CV_8UC1);
  }
}

TEST_F(DemoVideoTest, IMT091_HigherFrameRatesGiveTheFrameNearestEachQuarterSecond) {
  // 30 fps: frame k of the models is source frame round(7.5 k); 25 fps: round(6.25 k).
  for (const double fps : {30.0, 25.0, 10.0}) {
    write_video(dir_ + "/v.avi", numbered_frames(50, cv::Size(640, 480)), fps);
    const DemoVideo v = read_demo_video(dir_ + "/v.avi");
    EXPECT_EQ(v.source_frames, 50) << fps;
    const double step = fps / 4.0;
    std::size_t expected = 0;
    while (std::llround(static_cast<double>(expected) * step) <= 49) ++expected;
    ASSERT_EQ(v.frames.size(), expected) << fps;
    for (std::size_t k = 0; k < v.frames.size(); ++k) {
      EXPECT_EQ(index_of(v.frames[k]), std::llround(static_cast<double>(k) * step)) << fps << " fps, frame " << k;
    }
  }
}

TEST_F(DemoVideoTest, IMT092_WidePicturesKeepTheirCentreFourByThreePartScaledTo640x480) {
  // A 1280x720 picture: its centre 960x720 is what the models see, scaled by 2/3.
  cv::Mat f(720, 1280, CV_8UC1, cv::Scalar(30));
  f(cv::Rect(160, 0, 960, 720)).setTo(200);
  write_video(dir_ + "/wide.avi", {f, f}, 4.0);
  const DemoVideo v = read_demo_video(dir_ + "/wide.avi");
  EXPECT_EQ(v.source_width, 1280);
  EXPECT_EQ(v.source_height, 720);
  EXPECT_EQ(v.crop_x, 160.0);
  EXPECT_EQ(v.crop_w, 960.0);
  ASSERT_EQ(v.frames.size(), 2u);
  EXPECT_EQ(v.frames[0].cols, 640);
  EXPECT_EQ(v.frames[0].rows, 480);
  EXPECT_NEAR(cv::mean(v.frames[0])[0], 200.0, 2.0);  // none of the side bands
  const double in[4] = {460, 300, 30, 90};
  double m[4];
  demo_box_in_model_picture(v, in, m);
  EXPECT_DOUBLE_EQ(m[0], 200.0);
  EXPECT_DOUBLE_EQ(m[1], 200.0);
  EXPECT_DOUBLE_EQ(m[2], 20.0);
  EXPECT_DOUBLE_EQ(m[3], 60.0);
  // A box in a side band is outside what the models see: refused with where it must lie.
  const double side[4] = {40, 300, 30, 90};
  const std::string e = testing::error_of([&] { demo_box_in_model_picture(v, side, m); });
  EXPECT_NE(e.find("centre 4:3 part of the 1280x720 video"), std::string::npos) << e;
  EXPECT_NE(e.find("x 160..1120"), std::string::npos) << e;
  // A tall picture keeps its centre rows.
  cv::Mat t(1000, 600, CV_8UC1, cv::Scalar(30));
  t(cv::Rect(0, 275, 600, 450)).setTo(180);
  write_video(dir_ + "/tall.avi", {t}, 4.0);
  const DemoVideo vt = read_demo_video(dir_ + "/tall.avi");
  EXPECT_EQ(vt.crop_y, 275.0);
  EXPECT_EQ(vt.crop_h, 450.0);
  EXPECT_NEAR(cv::mean(vt.frames[0])[0], 180.0, 2.0);
}

TEST_F(DemoVideoTest, IMT093_ARenderedDemoAt28FpsAnd1280x960ReadsAsAt4FpsAnd640x480) {
  sim::ClipSpec spec;
  spec.style = sim::Style::kFollow;
  spec.seed = 11;
  spec.duration_s = 12.0;
  sim::Clip clip(spec);
  sim::ClipWriteOptions o;
  o.luma = sim::LumaFormat::kY8;
  o.write_video = true;
  sim::write_clip(clip, dir_ + "/demo.avi", o);
  const sim::ClipLabels labels = sim::read_labels(dir_ + "/demo.json");
  const sim::FrameTruth& f0 = labels.frames[0];
  const double box[4] = {f0.box_x, f0.box_y, f0.box_w, f0.box_h};
  const StyleExtraction native = extract_style_from_video(dir_ + "/demo.avi", box);
  // The same frames, each seven times at 28 fps and twice the size.
  const DemoVideo at4 = read_demo_video(dir_ + "/demo.avi");
  std::vector<cv::Mat> big;
  for (const cv::Mat& g : at4.frames) {
    cv::Mat b;
    cv::resize(g, b, cv::Size(1280, 960), 0, 0, cv::INTER_LINEAR);
    big.push_back(b);
  }
  write_video(dir_ + "/big.avi", big, 28.0, 7);
  const double big_box[4] = {2 * box[0], 2 * box[1], 2 * box[2], 2 * box[3]};
  const StyleExtraction r = extract_style_from_video(dir_ + "/big.avi", big_box);
  EXPECT_EQ(r.frames, native.frames);
  EXPECT_EQ(r.source_frames, 7 * native.frames);
  EXPECT_DOUBLE_EQ(r.source_fps, 28.0);
  EXPECT_EQ(r.source_width, 1280);
  ASSERT_EQ(r.file.n_segments, native.file.n_segments);
  for (std::size_t s = 0; s < r.file.n_segments; ++s) {
    EXPECT_EQ(r.file.segments[s].style, native.file.segments[s].style) << s;
    EXPECT_FLOAT_EQ(r.file.segments[s].duration_s, native.file.segments[s].duration_s) << s;
  }
  EXPECT_EQ(r.file.segments[0].style, static_cast<std::uint8_t>(sim::Style::kFollow));
}

TEST_F(DemoVideoTest, IMT094_VideosBelowFourFpsOrTooSmallAreRefusedWithTheReason) {
  write_video(dir_ + "/slow.avi", numbered_frames(6, cv::Size(640, 480)), 2.0);
  const std::string slow = testing::error_of([&] { (void)read_demo_video(dir_ + "/slow.avi"); });
  EXPECT_NE(slow.find("2 frames per second; the models need at least 4"), std::string::npos) << slow;
  write_video(dir_ + "/small.avi", numbered_frames(6, cv::Size(120, 90)), 4.0);
  const std::string small = testing::error_of([&] { (void)read_demo_video(dir_ + "/small.avi"); });
  EXPECT_NE(small.find("at least 160x120"), std::string::npos) << small;
  const std::string missing = testing::error_of([&] { (void)read_demo_video(dir_ + "/missing.avi"); });
  EXPECT_EQ(missing.rfind("cannot read", 0), 0u) << missing;
}

TEST_F(DemoVideoTest, IMT095_ABoxUnder1Point5PxOnceScaledIsRefused) {
  write_video(dir_ + "/big.avi", numbered_frames(2, cv::Size(1280, 960)), 4.0);
  const DemoVideo v = read_demo_video(dir_ + "/big.avi");
  const double box[4] = {600, 400, 2.5, 40};  // 1.25 px wide at 640x480
  double m[4];
  const std::string e = testing::error_of([&] { demo_box_in_model_picture(v, box, m); });
  EXPECT_NE(e.find("under 1.5 px"), std::string::npos) << e;
  const double ok[4] = {600, 400, 4, 40};
  demo_box_in_model_picture(v, ok, m);
  EXPECT_DOUBLE_EQ(m[2], 2.0);
}

}  // namespace
}  // namespace imitfilm::imitation
