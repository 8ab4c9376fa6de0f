// SideBySideWriter (REP-009..REP-011 in tools/report/README.md).
#include "tests/report/report_test_util.hpp"
#include "tools/report/side_by_side.hpp"

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include <limits>

namespace imitfilm::report {
namespace {


// Mean grey of one half of a read-back frame, below the caption strip, away from the edges.
double half_mean(const cv::Mat& frame, bool right) {
  const cv::Rect r((right ? kSideWidthPx : 0) + 40, kCaptionHeightPx + 40, kSideWidthPx - 80, kSideHeightPx - 80);
  return cv::mean(frame(r))[1];
}

TEST(SideBySide, WritesAReadableVideoOfTheDocumentedSize) {  // REP-009
  const test::TempDir tmp_dir;
  const auto& dir = tmp_dir.path;
  const std::string path = (dir / "sbs.avi").string();
  SideBySideWriter w;
  std::string err;
  ASSERT_TRUE(w.open(path, 25.0, err)) << err;
  const cv::Mat demo(480, 640, CV_8UC1, cv::Scalar(200));
  const cv::Mat small(240, 320, CV_8UC1, cv::Scalar(60));  // resized to 640x480
  for (int i = 0; i < 12; ++i) {
    ASSERT_TRUE(w.add(&demo, &small, "orbiting (demo)", "orbiting, p = 0.93", i / 25.0, err)) << err;
  }
  EXPECT_EQ(w.frames(), 12);
  ASSERT_TRUE(w.close(err)) << err;

  cv::VideoCapture cap(path);
  ASSERT_TRUE(cap.isOpened());
  EXPECT_EQ(static_cast<int>(cap.get(cv::CAP_PROP_FRAME_COUNT)), 12);
  EXPECT_EQ(static_cast<int>(cap.get(cv::CAP_PROP_FRAME_WIDTH)), kSideBySideWidthPx);
  EXPECT_EQ(static_cast<int>(cap.get(cv::CAP_PROP_FRAME_HEIGHT)), kSideBySideHeightPx);
  EXPECT_EQ(kSideBySideWidthPx, 1280);
  EXPECT_EQ(kSideBySideHeightPx, 528);
  cv::Mat f;
  int read = 0;
  while (cap.read(f)) {
    ASSERT_EQ(f.type(), CV_8UC3);
    EXPECT_NEAR(half_mean(f, false), 200, 8);
    EXPECT_NEAR(half_mean(f, true), 60, 8);
    // The last 16x16 block too (OpenCV 4.6's own MJPEG writer leaves it black).
    EXPECT_NEAR(cv::mean(f(cv::Rect(kSideBySideWidthPx - 16, kSideBySideHeightPx - 16, 16, 16)))[1], 60, 8);
    // The caption strip is dark grey with light text: some bright pixels in it.
    const cv::Mat strip = f(cv::Rect(0, 0, kSideBySideWidthPx, kCaptionHeightPx));
    cv::Mat grey;
    cv::extractChannel(strip, grey, 1);
    EXPECT_GT(cv::countNonZero(grey > 150), 100);
    ++read;
  }
  EXPECT_EQ(read, 12);
}

TEST(SideBySide, HoldsTheLastFrameAndIsBlackBeforeTheFirst) {  // REP-010
  const test::TempDir tmp_dir;
  const auto& dir = tmp_dir.path;
  const std::string path = (dir / "hold.avi").string();
  SideBySideWriter w;
  std::string err;
  ASSERT_TRUE(w.open(path, 10.0, err)) << err;
  const cv::Mat demo(480, 640, CV_8UC1, cv::Scalar(180));
  const cv::Mat cap_frame(480, 640, CV_8UC1, cv::Scalar(90));
  const cv::Mat empty;
  for (int i = 0; i < 10; ++i) {
    // The demo starts at frame 2; the capture stops after frame 4 (nullptr, then an empty Mat).
    const cv::Mat* d = i >= 2 ? &demo : nullptr;
    const cv::Mat* c = i <= 4 ? &cap_frame : (i % 2 ? &empty : nullptr);
    if (i == 6) {
      // A refused call (a float frame on the captured side) takes neither side.
      const cv::Mat white(480, 640, CV_8UC1, cv::Scalar(255));
      const cv::Mat floats(480, 640, CV_32FC1, cv::Scalar(0.5));
      EXPECT_FALSE(w.add(&white, &floats, "demo", "captured", i / 10.0, err));
      EXPECT_NE(err.find("captured"), std::string::npos) << err;
    }
    ASSERT_TRUE(w.add(d, c, "demo", "captured", i / 10.0, err)) << err;
  }
  ASSERT_TRUE(w.close(err)) << err;
  cv::VideoCapture cap(path);
  ASSERT_TRUE(cap.isOpened());
  cv::Mat f;
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(cap.read(f)) << i;
    if (i < 2) {
      EXPECT_LT(half_mean(f, false), 8) << i;
    } else {
      EXPECT_NEAR(half_mean(f, false), 180, 8) << i;
    }
    EXPECT_NEAR(half_mean(f, true), 90, 8) << i;  // held after frame 4
  }
}

TEST(SideBySide, BadUseIsAnError) {  // REP-011
  std::string err;
  SideBySideWriter w;
  const cv::Mat demo(480, 640, CV_8UC1, cv::Scalar(1));
  EXPECT_FALSE(w.add(&demo, &demo, "a", "b", 0, err));
  EXPECT_FALSE(err.empty());
  const std::string bad = "/nonexistent_imitfilm_dir/sub/sbs.avi";
  err.clear();
  EXPECT_FALSE(w.open(bad, 25.0, err));
  EXPECT_NE(err.find(bad), std::string::npos) << err;
  const test::TempDir tmp_dir;
  const auto& dir = tmp_dir.path;
  const std::string path = (dir / "x.avi").string();
  EXPECT_FALSE(w.open(path, 0.0, err));
  EXPECT_FALSE(w.open(path, std::numeric_limits<double>::quiet_NaN(), err));
  ASSERT_TRUE(w.open(path, 25.0, err)) << err;
  EXPECT_FALSE(w.open(path, 25.0, err));  // already open
  const cv::Mat floats(480, 640, CV_32FC1, cv::Scalar(0.5));
  err.clear();
  EXPECT_FALSE(w.add(&floats, nullptr, "a", "b", 0, err));
  EXPECT_NE(err.find("demo"), std::string::npos) << err;
  EXPECT_EQ(w.frames(), 0);
  ASSERT_TRUE(w.add(&demo, nullptr, "a", "b", 0, err)) << err;
  EXPECT_TRUE(w.close(err)) << err;
  EXPECT_FALSE(w.close(err));
}

}  // namespace
}  // namespace imitfilm::report
