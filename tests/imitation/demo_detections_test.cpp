// IMT-096..IMT-098: a detector's boxes for a demo video (tools/imitation/demo_detections.hpp): each
// frame of the models takes the detection nearest its time, mapped like the picture; a bad file is
// refused with its line; and a mixed demo read from its video finds its subject again after a
// fly-through's pass, where the tracker alone does not.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "sim/dataset/clip.hpp"
#include "sim/dataset/clip_writer.hpp"
#include "sim/groundtruth/labels_io.hpp"
#include "tests/imitation/flight_fixture.hpp"
#include "tools/imitation/demo_detections.hpp"
#include "tools/imitation/style_extract.hpp"

namespace imitfilm::imitation {
namespace {

void write_grey_video(const std::string& path, int frames, cv::Size size, double fps) {
  cv::VideoWriter w(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, size, true);
  ASSERT_TRUE(w.isOpened()) << path;
  const cv::Mat f(size, CV_8UC3, cv::Scalar(90, 90, 90));
  for (int i = 0; i < frames; ++i) w.write(f);
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream o(path);
  o << text;
}

class DemoDetectionsTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::make_temp_dir("demo_detections"); }
  void TearDown() override { testing::remove_tree(dir_); }
  std::string dir_;
};

TEST_F(DemoDetectionsTest, IMT096_EachFrameTakesTheNearestDetectionMappedLikeThePicture) {
  // 1280x720 at 30 fps: the models see the centre 960x720, scaled by 2/3, at 4 fps (frames at 0,
  // 0.25, 0.5 ... s); a detection counts within half a video frame (1/60 s) of such a time.
  write_grey_video(dir_ + "/v.avi", 60, cv::Size(1280, 720), 30.0);
  const DemoVideo v = read_demo_video(dir_ + "/v.avi");
  ASSERT_EQ(v.frames.size(), 8u);
  write_text(dir_ + "/d.txt",
             "# time_s,x,y,w,h\n"
             "0,460,300,30,90\n"
             "0.2333,460,300,30,90\n"  // 0.017 s before frame 1: too far
             "0.2667,490,330,60,120\n"  // 0.017 s after it: too far as well (tolerance 1/60 s)
             "0.5,100,300,90,90\n"      // half in the cut left side: clipped to the picture
             "0.75,20,300,40,90\n"      // entirely in the cut side: not used
             "1.0,700,400,3,60\n"       // 2 px wide once scaled: used (at least 1.5 px)
             "1.25,700,400,2,60\n"      // 1.33 px: not used
             "\n"
             "9.0,460,300,30,90\n");    // after the video's last frame: read, not used
  const DemoDetections d = read_demo_detections(dir_ + "/d.txt", v);
  EXPECT_EQ(d.lines, 8);
  EXPECT_EQ(d.used, 3);
  ASSERT_EQ(d.found.size(), 8u);
  EXPECT_EQ(d.found[0], 1);
  EXPECT_DOUBLE_EQ(d.box[0][0], 200.0);
  EXPECT_DOUBLE_EQ(d.box[0][1], 200.0);
  EXPECT_DOUBLE_EQ(d.box[0][2], 20.0);
  EXPECT_DOUBLE_EQ(d.box[0][3], 60.0);
  EXPECT_EQ(d.found[1], 0);
  EXPECT_EQ(d.found[2], 1);
  EXPECT_DOUBLE_EQ(d.box[2][0], 0.0);  // 100 px - 160 px crop = -60 px -> -40: clipped at 0
  EXPECT_NEAR(d.box[2][2], 20.0, 1e-9);
  EXPECT_EQ(d.found[3], 0);
  EXPECT_EQ(d.found[4], 1);
  EXPECT_NEAR(d.box[4][2], 2.0, 1e-9);
  EXPECT_EQ(d.found[5], 0);
}

TEST_F(DemoDetectionsTest, IMT097_ABadFileIsRefusedWithItsLine) {
  write_grey_video(dir_ + "/v.avi", 8, cv::Size(640, 480), 4.0);
  const DemoVideo v = read_demo_video(dir_ + "/v.avi");
  const auto err = [&](const std::string& text) {
    write_text(dir_ + "/d.txt", text);
    return testing::error_of([&] { (void)read_demo_detections(dir_ + "/d.txt", v); });
  };
  EXPECT_NE(err("0,1,2,3\n").find("d.txt:1: not five numbers"), std::string::npos);
  EXPECT_NE(err("# header\n0,1,2,3,4,5\n").find("d.txt:2: not five numbers"), std::string::npos);
  EXPECT_NE(err("0,1,2,x,4\n").find(":1: not five numbers"), std::string::npos);
  EXPECT_NE(err("0,1,2,nan,4\n").find(":1: not five numbers"), std::string::npos);
  EXPECT_NE(err("0.5,1,2,3,4\n0.25,1,2,3,4\n").find(":2: the time does not increase"), std::string::npos);
  EXPECT_NE(err("-1,1,2,3,4\n").find(":1: a negative time"), std::string::npos);
  EXPECT_NE(err("0,1,2,0,4\n").find(":1: a box without width or height"), std::string::npos);
  EXPECT_EQ(err("0,1,2,3,4\n"), "");
  const std::string missing = testing::error_of([&] { (void)read_demo_detections(dir_ + "/none.txt", v); });
  EXPECT_EQ(missing.rfind("cannot read the detections file", 0), 0u) << missing;
  // Without --box, the first frame's detection is the first box; with neither, a clear error.
  write_text(dir_ + "/late.txt", "0.5,300,200,20,60\n");
  const DemoDetections late = read_demo_detections(dir_ + "/late.txt", v);
  const std::string none = testing::error_of([&] { (void)extract_style_from_video(v, nullptr, &late); });
  EXPECT_NE(none.find("no first box"), std::string::npos) << none;
}

TEST_F(DemoDetectionsTest, IMT098_AMixedDemoFindsItsSubjectAgainAfterAFlyThroughsPass) {
  // Mixed demo 502: fly-through (the subject passes under the camera and is out of the picture),
  // then fly-by and follow with the subject back in view. Tracked from its first box alone, the
  // track is lost at the pass and the follow is read without a subject; with a detector's boxes
  // once a second (the labels' boxes, as a person detector would give them) it is read as follow.
  sim::ClipSpec spec;
  spec.seed = 502;
  spec.duration_s = 36.0;
  sim::Clip clip(spec);
  sim::ClipWriteOptions o;
  o.luma = sim::LumaFormat::kNone;
  o.write_video = true;
  sim::write_clip(clip, dir_ + "/demo.avi", o);
  const sim::ClipLabels labels = sim::read_labels(dir_ + "/demo.json");
  std::string text;
  int kept = 0;
  for (std::size_t i = 0; i < labels.frames.size(); i += 4) {
    const sim::FrameTruth& f = labels.frames[i];
    if (!f.visible) continue;
    char line[128];
    std::snprintf(line, sizeof line, "%.3f,%.2f,%.2f,%.2f,%.2f\n", static_cast<double>(i) / 4.0, f.box_x, f.box_y, f.box_w, f.box_h);
    text += line;
    ++kept;
  }
  write_text(dir_ + "/d.txt", text);
  const DemoVideo v = read_demo_video(dir_ + "/demo.avi");
  const DemoDetections d = read_demo_detections(dir_ + "/d.txt", v);
  EXPECT_EQ(d.used, kept);
  const sim::FrameTruth& f0 = labels.frames[0];
  const double box[4] = {f0.box_x, f0.box_y, f0.box_w, f0.box_h};
  const StyleExtraction tracked = extract_style_from_video(v, box);
  const StyleExtraction detected = extract_style_from_video(v, nullptr, &d);
  const auto last_style = [](const StyleExtraction& e) { return e.file.segments[e.file.n_segments - 1].style; };
  const auto follow = static_cast<std::uint8_t>(sim::Style::kFollow);
  std::printf("IMT-098: last segment %s from the first box alone, %s with detections on %d frames\n",
              film::to_string(static_cast<film::Style>(last_style(tracked))), film::to_string(static_cast<film::Style>(last_style(detected))),
              d.used);
  EXPECT_NE(last_style(tracked), follow);
  EXPECT_EQ(last_style(detected), follow);
  EXPECT_EQ(detected.detections_used, d.used);
  EXPECT_EQ(tracked.detections_used, -1);
}

}  // namespace
}  // namespace imitfilm::imitation
