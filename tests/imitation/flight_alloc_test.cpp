// IMT-020..IMT-022: a 60 s simulated imitation flight with the allocation guard sealed after init:
// no heap allocation inside flight code, no task past its work bound, no deadline missed; prints the
// vision and control tick wall times (median, max) on this machine. This binary links the
// allocation hooks (rt/alloc_hooks.cpp), so the counts are real counts (allocation_hooks is true).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "tests/imitation/flight_fixture.hpp"

namespace imitfilm::imitation::testing {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 == 1 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}
double max_of(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }

TEST(FlightAlloc, SixtySecondFlightAllocatesNothingAfterInit) {
  const std::string dir = make_temp_dir("alloc");
  ASSERT_FALSE(dir.empty());
  FlightSetup s;
  s.style_file = orbiting_style_file(dir, 60.0);
  s.scene_seed = 4;
  s.max_flight_s = 60.0;
  s.keep_frames = false;
  s.seal_allocations = true;
  s.log_path = dir + "/flight.log";
  const FlightResult r = fly(s);
  ASSERT_TRUE(r.ok) << r.error << "\n" << describe(r);
  EXPECT_TRUE(r.allocation_hooks) << "the hooks are not linked: a zero would prove nothing";
  EXPECT_EQ(r.flight_allocations, 0u);
  EXPECT_GE(r.flight_s, 59.9) << describe(r);
  EXPECT_EQ(r.work_bound_exceeded, 0u);
  EXPECT_EQ(r.deadline_misses, 0u);
  EXPECT_EQ(r.final_state, film::SafetyState::kActive) << describe(r);
  EXPECT_EQ(r.final_phase, film::app::LinkPhase::kFlying) << describe(r);
  EXPECT_GE(min_subject_distance_m(r), 2.5) << describe(r);
  const SetpointScan scan = scan_setpoints(s.log_path);
  EXPECT_TRUE(scan.error.empty()) << scan.error;
  EXPECT_GT(scan.setpoints, 2000u);  // 50 Hz for most of a minute
  EXPECT_EQ(scan.out_of_limits, 0u) << "first: " << scan.first_bad;
  ASSERT_FALSE(r.vision_tick_us.empty());
  ASSERT_FALSE(r.control_tick_us.empty());
  std::printf("flight: %.1f s simulated in %.1f s wall, %llu ticks, %llu setpoints applied\n", r.flight_s, r.wall_s,
              static_cast<unsigned long long>(r.ticks), static_cast<unsigned long long>(r.fc_setpoints));
  std::printf("vision tick:  median %.0f us, max %.0f us over %zu ticks\n", median(r.vision_tick_us), max_of(r.vision_tick_us),
              r.vision_tick_us.size());
  std::printf("control tick: median %.0f us, max %.0f us over %zu ticks\n", median(r.control_tick_us),
              max_of(r.control_tick_us), r.control_tick_us.size());
  std::printf("setpoints in the log: %llu, max horizontal %.2f m/s, vertical %.2f m/s, yaw %.1f deg/s\n",
              static_cast<unsigned long long>(scan.setpoints), scan.max_horizontal_m_s, scan.max_vertical_m_s,
              scan.max_yaw_deg_s);
  std::printf("max work per task:");
  for (std::uint32_t w : r.max_work) std::printf(" %u", w);
  std::printf("\n");
  remove_tree(dir);
}

}  // namespace
}  // namespace imitfilm::imitation::testing
