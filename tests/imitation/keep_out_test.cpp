// IMT-015 (DESIGN.md section 7, "at least 3 m from the subject and 2 m above its head when passing
// over it"), judged on the simulator's truth rather than on the runtime's estimate: a fly-through
// that really passes over the subject does so above the clearance height at every frame. The
// supervisor checks the whole one-second look-ahead path (a fast pass used to jump the cylinder),
// and the fly-through planner climbs before the pass (film/app/shot_planner.hpp).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/imitation/flight_fixture.hpp"

namespace imitfilm::imitation::testing {
namespace {

TEST(KeepOut, FlyThroughPassesOverTheSubjectAboveTheClearance) {
  const std::string dir = make_temp_dir("keepout");
  // The closed loop's fourth fly-through (demo seed 103, scene 1003): it passes within 1.7 m. Before
  // the fix it crossed the cylinder 0.49 m below the clearance (head + 2 m); now 1.16 m above it.
  FlightSetup s;
  s.style_file = demo_style_file(dir, sim::Style::kFlyThrough, 103, 20.0);
  s.scene_seed = 1003;
  s.keep_frames = false;
  const FlightResult r = fly(s);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_FALSE(r.truths.empty());
  const film::SafetyLimits limits{};
  int near = 0;
  double worst_margin = INFINITY, closest = INFINITY;
  for (const sim::FrameTruth& f : r.truths) {
    const Eigen::Vector3d d = f.camera.position_m - f.subject_position_m;
    const double h = std::hypot(d.x(), d.y());
    closest = std::min(closest, h);
    if (h >= limits.min_subject_distance_m) continue;
    ++near;
    // Height over the subject's real head (the runtime assumes 1.75 m; the scene's is 1.6-1.9 m).
    worst_margin = std::min(worst_margin, d.z() - f.subject_height_m - limits.min_clearance_over_head_m);
  }
  std::printf("closest horizontal approach %.2f m, %d frames within %.0f m, worst margin over head + %.0f m: %.2f m\n",
              closest, near, limits.min_subject_distance_m, limits.min_clearance_over_head_m, worst_margin);
  ASSERT_GT(near, 0) << "the flight never came within 3 m: nothing was tested";
  EXPECT_GE(worst_margin, 0.0);
  remove_tree(dir);
}

}  // namespace
}  // namespace imitfilm::imitation::testing
