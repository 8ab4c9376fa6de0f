// IMT-075: the demo camera's action estimated from rendered demos (the motion field of
// models/features, as `imitfilm style` computes it) against the demo camera's true action in the
// labels, at every snippet's last frame (where a segment's initial action is taken); and the
// subject's orientation estimated from its travel against the labels' at every frame it is in view.
//
// By default one 12 s demo per style is rendered into a temporary folder. To measure over a demo
// set, name a file that lists labels files (one per line) in IMITFILM_CAMERA_MOTION_LABELS: the
// test then prints the figures over those demos (tools/imitation/README.md quotes them) and holds
// them to the same limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "models/features/extract.hpp"
#include "sim/dataset/clip.hpp"
#include "sim/dataset/clip_writer.hpp"
#include "sim/groundtruth/labels_io.hpp"
#include "tests/imitation/flight_fixture.hpp"
#include "tools/imitation/demo_camera_motion.hpp"
#include "tools/imitation/demo_subject_orientation.hpp"

namespace imitfilm::imitation {
namespace {

struct Agreement {
  int snippets = 0;
  int turning = 0, turning_sign_right = 0;  // |true w.z| > 0.05 rad/s
  int moving = 0, moving_known = 0;         // true v defined
  std::vector<double> yaw_rate_error, direction_error_deg, tilt_error_deg;
  std::vector<double> orientation_error_deg;  // every frame with the subject in view
  int orientation_frames = 0, orientation_known = 0;
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

void compare(const std::string& labels_path, Agreement& a) {
  const models::features::ClipFeatures c = models::features::extract_clip(labels_path);
  const sim::ClipLabels labels = sim::read_labels(labels_path);
  const DemoCameraMotion d = estimate_demo_camera_motion(c.fg, c.bg, c.frames);
  const SubjectOrientation o = estimate_subject_orientation(c.fg, d, c.frames, 4.0);
  for (int t = 0; t < c.frames; ++t) {
    const float* f = c.fg.data() + static_cast<std::size_t>(t) * 6;
    if (f[3] <= 0.0f) continue;
    const double diff = std::atan2(f[4], f[5]) - std::atan2(o.orient[static_cast<std::size_t>(t) * 2], o.orient[static_cast<std::size_t>(t) * 2 + 1]);
    a.orientation_error_deg.push_back(std::abs(std::remainder(diff, 2.0 * 3.14159265358979)) * 180.0 / 3.14159265358979);
    ++a.orientation_frames;
    a.orientation_known += o.known[static_cast<std::size_t>(t)];
  }
  for (int t = 7; t < c.frames; t += 4) {
    const float* truth = c.action.data() + static_cast<std::size_t>(t) * 7;
    const float* est = d.action.data() + static_cast<std::size_t>(t) * 7;
    ++a.snippets;
    a.yaw_rate_error.push_back(std::abs(truth[2] - est[2]));
    a.tilt_error_deg.push_back(std::abs(d.pitch_rad[static_cast<std::size_t>(t)] - labels.frames[static_cast<std::size_t>(t)].camera.pitch_rad) *
                               180.0 / 3.14159265358979);
    if (std::abs(truth[2]) > 0.05f) {
      ++a.turning;
      a.turning_sign_right += (truth[2] > 0) == (est[2] > 0) ? 1 : 0;
    }
    const double tn = std::sqrt(truth[3] * truth[3] + truth[4] * truth[4] + truth[5] * truth[5]);
    const double en = std::sqrt(est[3] * est[3] + est[4] * est[4] + est[5] * est[5]);
    if (tn > 0.5) {
      ++a.moving;
      if (en > 0.5) {
        ++a.moving_known;
        const double cosang = (truth[3] * est[3] + truth[4] * est[4] + truth[5] * est[5]) / (tn * en);
        a.direction_error_deg.push_back(std::acos(std::clamp(cosang, -1.0, 1.0)) * 180.0 / 3.14159265358979);
      }
    }
  }
}

TEST(DemoCameraMotionRendered, IMT075_EstimatesAgreeWithTheLabels) {
  std::vector<std::string> paths;
  std::string dir;
  if (const char* list = std::getenv("IMITFILM_CAMERA_MOTION_LABELS")) {
    std::ifstream in(list);
    ASSERT_TRUE(in) << "cannot read " << list;
    for (std::string line; std::getline(in, line);) {
      if (!line.empty()) paths.push_back(line);
    }
  } else {
    dir = testing::make_temp_dir("camera-motion");
    ASSERT_FALSE(dir.empty());
    const sim::Style styles[] = {sim::Style::kFlyBy, sim::Style::kFlyThrough, sim::Style::kFollow, sim::Style::kOrbiting,
                                 sim::Style::kSuperDolly};
    for (const sim::Style st : styles) {
      sim::ClipSpec spec;
      spec.style = st;
      spec.seed = 21;
      spec.duration_s = 12.0;
      sim::Clip clip(spec);
      const std::string video = dir + "/" + sim::to_string(st) + ".avi";
      sim::ClipWriteOptions options;
      options.luma = sim::LumaFormat::kY8;
      options.write_video = false;
      sim::write_clip(clip, video, options);
      paths.push_back(sim::clip_files_for(video, sim::LumaFormat::kY8).labels);
    }
  }
  ASSERT_FALSE(paths.empty());
  Agreement a;
  for (const std::string& p : paths) compare(p, a);
  testing::remove_tree(dir);
  std::printf("%zu demos, %d snippet ends: yaw rate error median %.3f, 90th percentile %.3f rad/s; sign right %d of %d "
              "turning (|w.z| > 0.05); v known %d of %d, direction error median %.1f, 90th percentile %.1f deg; tilt error "
              "median %.1f, 90th percentile %.1f deg; orientation known in %d of %d frames with the subject in view, error median %.1f, "
              "90th percentile %.1f deg\n",
              paths.size(), a.snippets, quantile(a.yaw_rate_error, 0.5), quantile(a.yaw_rate_error, 0.9), a.turning_sign_right,
              a.turning, a.moving_known, a.moving, quantile(a.direction_error_deg, 0.5), quantile(a.direction_error_deg, 0.9),
              quantile(a.tilt_error_deg, 0.5), quantile(a.tilt_error_deg, 0.9), a.orientation_known, a.orientation_frames,
              quantile(a.orientation_error_deg, 0.5), quantile(a.orientation_error_deg, 0.9));
  ASSERT_GT(a.turning, 0);
  ASSERT_GT(a.moving, 0);
  // Limits with room over what the 300 demos of seeds 100-159 measured (README): a quarter of that
  // room is noise of a small set, the rest says the estimator broke.
  EXPECT_LT(quantile(a.yaw_rate_error, 0.5), 0.02);
  EXPECT_GE(a.turning_sign_right, (95 * a.turning) / 100);
  EXPECT_GE(a.moving_known, (95 * a.moving) / 100);
  EXPECT_LT(quantile(a.direction_error_deg, 0.5), 6.0);
  EXPECT_LT(quantile(a.tilt_error_deg, 0.5), 3.0);
  // The orientation (300 demos: known in 95 % of the frames with the subject in view, error median
  // 5.7 degrees; its tail is wide: 90th percentile 92).
  EXPECT_GE(a.orientation_known, (80 * a.orientation_frames) / 100);
  EXPECT_LT(quantile(a.orientation_error_deg, 0.5), 15.0);
}

}  // namespace
}  // namespace imitfilm::imitation
