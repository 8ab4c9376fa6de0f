// SimDetector: the external-detector port's simulated detector. SCL-030..032.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/closed_loop/sim_detector.hpp"

using namespace imitfilm::sim;

namespace {

FrameTruth visible_box(double x, double y, double w, double h) {
  FrameTruth f;
  f.box_x = x, f.box_y = y, f.box_w = w, f.box_h = h;
  f.visible = true;
  f.visible_fraction = 1.0;
  return f;
}

struct Stats {
  double mean = 0, sd = 0;
};
Stats stats(const std::vector<double>& v) {
  Stats s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.sd += (x - s.mean) * (x - s.mean);
  s.sd = std::sqrt(s.sd / static_cast<double>(v.size() - 1));
  return s;
}

}  // namespace

TEST(SimDetector, SCL_030_NothingWhenNotVisibleAndMissesAtTheirRate) {
  SimDetector det(DetectorConfig{});
  FrameTruth hidden = visible_box(300, 200, 40, 100);
  hidden.visible = false;
  for (int i = 0; i < 200; ++i) EXPECT_FALSE(det.detect(hidden).found);
  EXPECT_TRUE(det.detect(visible_box(300, 200, 40, 100)).found);

  DetectorConfig c;
  c.miss_probability = 0.3;
  c.seed = 4;
  SimDetector missing(c);
  int found = 0;
  for (int i = 0; i < 2000; ++i) found += missing.detect(visible_box(300, 200, 40, 100)).found ? 1 : 0;
  EXPECT_GT(found, 1300);  // 1400 expected, sd 20
  EXPECT_LT(found, 1500);
}

TEST(SimDetector, SCL_031_NoiseStatisticsOver2000Draws) {
  SimDetector det(DetectorConfig{});
  std::vector<double> cx, cy, w, h;
  for (int i = 0; i < 2000; ++i) {
    const Detection d = det.detect(visible_box(300, 190, 40, 100));
    ASSERT_TRUE(d.found);
    cx.push_back(d.cx_px), cy.push_back(d.cy_px), w.push_back(d.w_px), h.push_back(d.h_px);
  }
  // Centre sigma 0.03 x 100 px = 3 px each axis; size sigma 4% of 40 and 100 px. Bounds: mean within
  // 5 standard errors, sd within 10%.
  const Stats sx = stats(cx), sy = stats(cy), sw = stats(w), sh = stats(h);
  EXPECT_NEAR(sx.mean, 320.0, 5 * 3.0 / std::sqrt(2000.0));
  EXPECT_NEAR(sy.mean, 240.0, 5 * 3.0 / std::sqrt(2000.0));
  EXPECT_NEAR(sx.sd, 3.0, 0.3);
  EXPECT_NEAR(sy.sd, 3.0, 0.3);
  EXPECT_NEAR(sw.mean, 40.0, 5 * 1.6 / std::sqrt(2000.0));
  EXPECT_NEAR(sw.sd, 1.6, 0.16);
  EXPECT_NEAR(sh.mean, 100.0, 5 * 4.0 / std::sqrt(2000.0));
  EXPECT_NEAR(sh.sd, 4.0, 0.4);
}

TEST(SimDetector, SCL_032_DeterministicAndClippedToTheImage) {
  DetectorConfig c;
  c.seed = 77;
  c.miss_probability = 0.1;
  SimDetector a(c), b(c);
  c.seed = 78;
  SimDetector other(c);
  int differ = 0;
  for (int i = 0; i < 100; ++i) {
    const FrameTruth f = visible_box(100 + i, 150, 30, 90);
    const Detection da = a.detect(f), db = b.detect(f), dc = other.detect(f);
    EXPECT_EQ(da.found, db.found);
    EXPECT_EQ(da.cx_px, db.cx_px);
    EXPECT_EQ(da.h_px, db.h_px);
    differ += (da.cx_px != dc.cx_px) ? 1 : 0;
  }
  EXPECT_GT(differ, 90);
  // A box at the right and bottom edges, big noise: every detection stays inside the image.
  c.centre_sigma_frac = 0.5;
  c.size_sigma_frac = 0.5;
  c.miss_probability = 0.0;
  SimDetector wild(c);
  int found = 0;
  for (int i = 0; i < 500; ++i) {
    const Detection d = wild.detect(visible_box(610, 400, 30, 80));
    if (!d.found) continue;
    ++found;
    EXPECT_GE(d.cx_px - 0.5 * d.w_px, 0.0);
    EXPECT_LE(d.cx_px + 0.5 * d.w_px, 640.0 + 1e-9);
    EXPECT_GE(d.cy_px - 0.5 * d.h_px, 0.0);
    EXPECT_LE(d.cy_px + 0.5 * d.h_px, 480.0 + 1e-9);
    EXPECT_GT(d.w_px, 0.0);
    EXPECT_GT(d.h_px, 0.0);
  }
  EXPECT_GT(found, 250);  // a centre thrown far off the image leaves an empty box: not found
  EXPECT_LT(found, 500);
}
