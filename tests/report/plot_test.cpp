// The three plots of the flight report (REP-001..REP-006 in tools/report/README.md).
#include "tests/report/report_test_util.hpp"
#include "tools/report/flight_report.hpp"
#include "tools/report/style_palette.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <limits>

namespace imitfilm::report {
namespace {

using test::count_near;
using test::count_not_white;

// Layout facts of the README: the probability legend is right of x = 740, the top-down plot area is
// (90, 50, 640, 640), the action panels start at y = 40, 260, 480 and span x 80..740.
const cv::Rect kProbData{0, 0, 740, 400};
const cv::Rect kTopdownArea{90, 50, 640, 640};
cv::Rect action_panel(int k) { return {80, 40 + 220 * k, 660, 190}; }

constexpr int kTol = 10;        // per channel, for antialiased line cores
constexpr int kMinPixels = 60;  // a data line across the plot has hundreds

ProbabilityTrace smooth_trace(int rows) {
  ProbabilityTrace tr;
  for (int i = 0; i < rows; ++i) {
    const double t = 0.5 * i;
    tr.t_s.push_back(t);
    std::array<float, kStyles> p{};
    float sum = 0;
    for (int s = 0; s < kStyles; ++s) {
      p[static_cast<std::size_t>(s)] = static_cast<float>(1.2 + std::sin(0.3 * t + 1.3 * s));
      sum += p[static_cast<std::size_t>(s)];
    }
    for (float& v : p) v /= sum;
    tr.p.push_back(p);
  }
  return tr;
}

TEST(ReportPlots, StyleNamesInPaperOrder) {  // REP-001
  EXPECT_STREQ(style_name(0), "fly-by");
  EXPECT_STREQ(style_name(1), "fly-through");
  EXPECT_STREQ(style_name(2), "follow");
  EXPECT_STREQ(style_name(3), "orbiting");
  EXPECT_STREQ(style_name(4), "super-dolly");
  EXPECT_STREQ(style_name(-1), "?");
  EXPECT_STREQ(style_name(5), "?");
  // The colours are far apart, so that the plots (and these tests) can tell them apart.
  for (int a = 0; a < kStyles; ++a) {
    for (int b = a + 1; b < kStyles; ++b) {
      const cv::Scalar d = style_color(a) - style_color(b);
      EXPECT_GT(std::fabs(d[0]) + std::fabs(d[1]) + std::fabs(d[2]), 3.0 * kTol * 3) << a << " " << b;
    }
  }
}

TEST(ReportPlots, ProbabilitiesDrawEveryStyleWithData) {  // REP-002
  const test::TempDir tmp_dir;
  const auto& dir = tmp_dir.path;
  const std::string png = (dir / "p.png").string();
  std::string err;
  ASSERT_TRUE(plot_probabilities(smooth_trace(60), {{10.0}, {20.0}}, "demo", png, err)) << err;
  const cv::Mat img = cv::imread(png, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 900);
  EXPECT_EQ(img.rows, 400);
  EXPECT_EQ(img.at<cv::Vec3b>(2, 2), cv::Vec3b(255, 255, 255));  // white background
  for (int s = 0; s < kStyles; ++s) {
    EXPECT_GT(count_near(img, kProbData, style_color(s), kTol), kMinPixels) << style_name(s);
  }
  // The cuts: grey dashed verticals inside the plot area, absent from the same plot without cuts.
  const std::string png2 = (dir / "p2.png").string();
  ASSERT_TRUE(plot_probabilities(smooth_trace(60), {}, "demo", png2, err)) << err;
  const cv::Mat no_cuts = cv::imread(png2, cv::IMREAD_COLOR);
  const cv::Rect inner(82, 42, 636, 286);
  EXPECT_GT(count_near(img, inner, kCutColor, kTol), count_near(no_cuts, inner, kCutColor, kTol) + 100);
}

TEST(ReportPlots, ProbabilitiesSkipAStyleWithoutFiniteData) {  // REP-002
  ProbabilityTrace tr = smooth_trace(40);
  for (auto& row : tr.p) row[3] = std::numeric_limits<float>::quiet_NaN();  // orbiting never finite
  tr.p[5][0] = std::numeric_limits<float>::infinity();                      // a gap in fly-by
  const test::TempDir tmp_dir;
  const auto& dir = tmp_dir.path;
  const std::string png = (dir / "p.png").string();
  std::string err;
  ASSERT_TRUE(plot_probabilities(tr, {}, "nan", png, err)) << err;
  const cv::Mat img = cv::imread(png, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(count_near(img, kProbData, style_color(3), kTol), 0);
  EXPECT_GT(count_near(img, kProbData, style_color(0), kTol), kMinPixels);
  EXPECT_GT(count_near(img, kProbData, style_color(4), kTol), kMinPixels);
}

TEST(ReportPlots, ExtremeAndMismatchedInputsStillGivePlots) {  // REP-002, REP-005, REP-006
  const double inf = std::numeric_limits<double>::infinity();
  ProbabilityTrace tr;
  tr.t_s = {-1e12, 0.0, 1e12, inf};
  tr.p = {{1e30f, -1e30f, 0.5f, 0.5f, 0.5f}, {0.2f, 0.2f, 0.2f, 0.2f, 0.2f}};  // fewer rows than times
  PathXY same{{5, 5, 5}, {5, 5, 5}};  // one point, zero extent
  PathXY far{{-1e9, 1e9}, {0, inf}};
  ActionTrace at;
  at.t_s = {1.0, 1.0};  // zero time span
  at.commanded = {{1e20f, 0, 0, 0, 0, 0, 0}};
  const test::TempDir tmp_dir;
  std::string err;
  for (int k = 0; k < 4; ++k) {
    // (A fixed list of names: "x" + std::to_string(k) trips GCC 12's false -Wrestrict at -O3.)
    const char* const names[4] = {"x0.png", "x1.png", "x2.png", "x3.png"};
    const std::string png = (tmp_dir.path / names[k]).string();
    bool ok = false;
    if (k == 0) ok = plot_probabilities(tr, {{-inf}, {3.0}}, "extreme", png, err);
    if (k == 1) ok = plot_topdown(same, same, {0.0}, "one point", png, err);  // yaw of the wrong length
    if (k == 2) ok = plot_topdown(far, same, {}, "far", png, err);
    if (k == 3) ok = plot_actions(at, "flat", png, err);
    ASSERT_TRUE(ok) << k << ": " << err;
    EXPECT_FALSE(cv::imread(png, cv::IMREAD_COLOR).empty()) << k;
  }
}

TEST(ReportPlots, EmptyInputsGiveNoDataPlots) {  // REP-003
  const test::TempDir tmp_dir;
  const auto& dir = tmp_dir.path;
  std::string err;
  const std::string p1 = (dir / "p.png").string(), p2 = (dir / "t.png").string(), p3 = (dir / "a.png").string();
  ASSERT_TRUE(plot_probabilities({}, {{3.0}}, "empty", p1, err)) << err;
  ASSERT_TRUE(plot_topdown({}, {}, {}, "empty", p2, err)) << err;
  ASSERT_TRUE(plot_actions({}, "empty", p3, err)) << err;
  const cv::Mat a = cv::imread(p1, cv::IMREAD_COLOR), b = cv::imread(p2, cv::IMREAD_COLOR),
                c = cv::imread(p3, cv::IMREAD_COLOR);
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(b.empty());
  ASSERT_FALSE(c.empty());
  EXPECT_EQ(a.size(), cv::Size(900, 400));
  EXPECT_EQ(b.size(), cv::Size(800, 800));
  EXPECT_EQ(c.size(), cv::Size(900, 720));
  // "no data" in grey in the middle of the area; no data colours anywhere.
  EXPECT_GT(count_near(a, cv::Rect(300, 150, 300, 80), kCutColor, kTol), 100);
  EXPECT_GT(count_near(b, cv::Rect(300, 320, 250, 80), kCutColor, kTol), 100);
  for (int k = 0; k < 3; ++k) {
    const cv::Rect r = action_panel(k);
    EXPECT_GT(count_near(c, cv::Rect(r.x + 200, r.y + 50, 260, 90), kCutColor, kTol), 100) << k;
  }
  for (int s = 0; s < kStyles; ++s) EXPECT_EQ(count_near(a, kProbData, style_color(s), kTol), 0);
  EXPECT_EQ(count_near(b, kTopdownArea, kDroneColor, kTol), 0);
  EXPECT_EQ(count_near(b, kTopdownArea, kSubjectColor, kTol), 0);
  // Not blank: axes, title and the "no data" text.
  EXPECT_GT(count_not_white(a, cv::Rect(0, 0, 900, 400)), 1000);
}

TEST(ReportPlots, UnwritablePathIsAnErrorNamingThePath) {  // REP-004
  const std::string bad = "/nonexistent_imitfilm_dir/sub/plot.png";
  std::string err;
  EXPECT_FALSE(plot_probabilities(smooth_trace(5), {}, "x", bad, err));
  EXPECT_NE(err.find(bad), std::string::npos) << err;
  err.clear();
  EXPECT_FALSE(plot_topdown({{0, 1}, {0, 1}}, {}, {}, "x", bad, err));
  EXPECT_NE(err.find(bad), std::string::npos) << err;
  err.clear();
  EXPECT_FALSE(plot_actions({}, "x", bad, err));
  EXPECT_NE(err.find(bad), std::string::npos) << err;
}

TEST(ReportPlots, TopdownHasBothPathsWithEqualAxes) {  // REP-005
  // Drone: a circle of radius 10 m around the origin; subject: a line out to x = 30 m, so the data
  // span is twice as wide as high. With equal axes the circle stays round.
  PathXY drone, subject;
  std::vector<double> yaw;
  for (int i = 0; i <= 400; ++i) {
    const double a = 2.0 * 3.14159265358979 * i / 400.0;
    drone.x_m.push_back(10.0 * std::cos(a));
    drone.y_m.push_back(10.0 * std::sin(a));
    yaw.push_back(a + 3.14159265358979);  // looking at the centre
    subject.x_m.push_back(30.0 * i / 400.0);
    subject.y_m.push_back(0.0);
  }
  const test::TempDir tmp_dir;
  const auto& dir = tmp_dir.path;
  const std::string png = (dir / "t.png").string();
  std::string err;
  ASSERT_TRUE(plot_topdown(drone, subject, yaw, "orbit", png, err)) << err;
  const cv::Mat img = cv::imread(png, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.size(), cv::Size(800, 800));
  EXPECT_GT(count_near(img, kTopdownArea, kSubjectColor, kTol), kMinPixels);
  EXPECT_GT(count_near(img, kTopdownArea, kDroneColor, kTol), kMinPixels);
  // Bounding box of the drone's pixels.
  int x0 = 10000, x1 = -1, y0 = 10000, y1 = -1;
  for (int y = kTopdownArea.y; y < kTopdownArea.y + kTopdownArea.height; ++y) {
    for (int x = kTopdownArea.x; x < kTopdownArea.x + kTopdownArea.width; ++x) {
      if (count_near(img, cv::Rect(x, y, 1, 1), kDroneColor, kTol) == 1) {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
    }
  }
  const int w = x1 - x0, h = y1 - y0;
  EXPECT_GT(w, 150);  // the circle is 20 m of a 44 m wide view: about 290 px
  EXPECT_NEAR(w, h, 15);
}

TEST(ReportPlots, ActionsDrawCommandedAndMeasuredInThreePanels) {  // REP-006
  ActionTrace tr;
  for (int i = 0; i < 200; ++i) {
    const double t = 0.02 * i;
    tr.t_s.push_back(t);
    std::array<float, 7> c{};
    for (int k = 0; k < 3; ++k) c[static_cast<std::size_t>(k)] = static_cast<float>(0.5 * std::sin(t + k));
    const double n = std::sqrt(3.0);
    for (int k = 3; k < 6; ++k) c[static_cast<std::size_t>(k)] = static_cast<float>((k - 4.0 + std::cos(t)) / n);
    c[6] = static_cast<float>(0.3 + 0.05 * std::sin(t));
    tr.commanded.push_back(c);
    std::array<float, 7> m = c;
    for (float& v : m) v *= 0.9f;
    tr.measured.push_back(m);
  }
  const test::TempDir tmp_dir;
  const auto& dir = tmp_dir.path;
  const std::string png = (dir / "a.png").string(), empty_png = (dir / "e.png").string();
  std::string err;
  ASSERT_TRUE(plot_actions(tr, "actions", png, err)) << err;
  ASSERT_TRUE(plot_actions({}, "actions", empty_png, err)) << err;
  const cv::Mat img = cv::imread(png, cv::IMREAD_COLOR), empty = cv::imread(empty_png, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.size(), cv::Size(900, 720));
  for (int k = 0; k < 2; ++k) {
    for (int a = 0; a < 3; ++a) {
      EXPECT_GT(count_near(img, action_panel(k), axis_color(a), kTol), kMinPixels) << "panel " << k << " axis " << a;
    }
  }
  // s is drawn in black: more ink in its panel than in the no-data panel.
  const cv::Rect inner(action_panel(2).x + 2, action_panel(2).y + 2, 650, 180);
  EXPECT_GT(count_near(img, inner, kInkColor, 60), count_near(empty, inner, kInkColor, 60) + 200);
}

}  // namespace
}  // namespace imitfilm::report
