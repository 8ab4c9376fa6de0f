// Board configuration: devices, intrinsics, placement, work bounds against the components that own
// the capacities, and budgets recomputed independently (boards/README.md, BRD-*).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>
#include <string>

#include "boards/common/budget.hpp"
#include "boards/common/work_bounds.hpp"
#include "boards/host-sim/board.hpp"
#include "boards/tx2-m100/board.hpp"
#include "film/perception/subject_tracker.hpp"
#include "hal/serial/serial_port.hpp"
#include "kernels/klt/klt_types.hpp"
#include "kernels/klt/motion_field.hpp"
#include "kernels/klt/tracks.hpp"
#include "rt/schedule.hpp"

namespace b = imitfilm::boards;
namespace rt = imitfilm::rt;

namespace {

constexpr double kPi = 3.14159265358979323846;

// BRD-001: the devices of the TX2 board.
TEST(Boards, Tx2DevicesAreTheDesignOnes) {
  EXPECT_STREQ(b::tx2_m100::kDjiSerial.path, "/dev/ttyTHS2");
  EXPECT_EQ(b::tx2_m100::kDjiSerial.baud, imitfilm::hal::serial::kDefaultBaud);
  EXPECT_EQ(b::tx2_m100::kDjiSerial.baud, 230400u);
  EXPECT_STREQ(b::tx2_m100::kDjiSerialPathFtdi, "/dev/ttyUSB0");
  EXPECT_STREQ(b::tx2_m100::kCan.ifname, "can0");
  EXPECT_EQ(b::tx2_m100::kCan.bitrate_bps, 1'000'000u);
  EXPECT_STREQ(b::tx2_m100::kCamera.path, "/dev/video0");
  EXPECT_EQ(b::tx2_m100::kCamera.width_px, static_cast<std::uint32_t>(imitfilm::klt::kMaxWidth));
  EXPECT_EQ(b::tx2_m100::kCamera.height_px, static_cast<std::uint32_t>(imitfilm::klt::kMaxHeight));
  EXPECT_EQ(b::tx2_m100::kCamera.format, imitfilm::hal::camera::PixelFormat::kGrey);
  EXPECT_EQ(b::tx2_m100::kCamera.fallback_format, imitfilm::hal::camera::PixelFormat::kYuyv);
}

// BRD-002: intrinsics from the X3's 94 deg diagonal field of view.
TEST(Boards, IntrinsicsFollowTheDiagonalFieldOfView) {
  for (const b::CameraIntrinsics& k : {b::tx2_m100::kIntrinsics, b::host_sim::kIntrinsics}) {
    const double half_diag = 0.5 * std::hypot(static_cast<double>(k.width_px), static_cast<double>(k.height_px));
    const double f = half_diag / std::tan(0.5 * b::tx2_m100::kDiagonalFovDeg * kPi / 180.0);
    EXPECT_NEAR(k.fx_px, f, 0.05);
    EXPECT_NEAR(k.fy_px, f, 0.05);
    EXPECT_FLOAT_EQ(k.cx_px, 0.5f * static_cast<float>(k.width_px));
    EXPECT_FLOAT_EQ(k.cy_px, 0.5f * static_cast<float>(k.height_px));
  }
}

// BRD-003: control and link apart from vision, nothing on the Denver cores (1, 2), CPUs exist.
TEST(Boards, Tx2PlacementKeepsControlAndLinkApartFromVision) {
  const auto& g = b::tx2_m100::kGroups;
  EXPECT_NE(g[b::kLink].cpu, g[b::kVision].cpu);
  EXPECT_NE(g[b::kControl].cpu, g[b::kVision].cpu);
  const std::set<int> a57 = {0, 3, 4, 5};
  for (const auto& grp : g) EXPECT_EQ(a57.count(grp.cpu), 1u) << grp.name << " on CPU " << grp.cpu;
  EXPECT_EQ(a57.count(b::tx2_m100::kDispatcherCpu), 1u);
  EXPECT_EQ(a57.count(b::tx2_m100::kLogThreadCpu), 1u);
  EXPECT_STREQ(b::tx2_m100::kProcessCpuList, "0 3 4 5");
  // Rate-monotonic: faster group, higher priority.
  EXPECT_GT(g[b::kLink].priority, g[b::kControl].priority);
  EXPECT_GT(g[b::kControl].priority, g[b::kVision].priority);
  EXPECT_GT(g[b::kVision].priority, g[b::kHealth].priority);
}

// BRD-004: the rates of DESIGN.md section 3.
TEST(Boards, RatesAreTheDesignOnes) {
  for (const rt::ScheduleTable* s : {&b::tx2_m100::kSchedule, &b::host_sim::kSchedule}) {
    EXPECT_EQ(s->base_period_us, 10'000u);
    EXPECT_EQ(1'000'000 / s->period_us(b::kLink), 100u);
    EXPECT_EQ(1'000'000 / s->period_us(b::kControl), 50u);
    EXPECT_EQ(1'000'000 / s->period_us(b::kVision), 4u);
    EXPECT_EQ(1'000'000 / s->period_us(b::kHealth), 1u);
  }
}

// BRD-010: exactly the task names the pipeline uses, in their groups, in the order a job runs them
// (the tracking controller before the supervisor that gates it, the subject before the background).
TEST(Boards, TaskTableHasThePipelinesTasks) {
  const struct {
    const char* name;
    std::uint8_t group;
  } expected[] = {{"dji_link", b::kLink},          {"can_link", b::kLink},
                  {"state_estimate", b::kControl}, {"tracking_control", b::kControl},
                  {"safety_supervisor", b::kControl}, {"camera_frame", b::kVision},
                  {"subject_track", b::kVision},   {"klt_motion_field", b::kVision},
                  {"snippet_embed", b::kVision},   {"action_network", b::kVision},
                  {"camera_motion", b::kVision},   {"health", b::kHealth}};
  ASSERT_EQ(std::size(expected), b::kTaskCount);
  for (std::size_t i = 0; i < b::kTaskCount; ++i) {
    EXPECT_STREQ(b::kTaskDefs[i].name, expected[i].name);
    EXPECT_EQ(b::kTaskDefs[i].group, expected[i].group) << expected[i].name;
    EXPECT_EQ(b::task_index(expected[i].name), i);
    EXPECT_STREQ(b::tx2_m100::kTasks[i].name, expected[i].name);
  }
  EXPECT_EQ(b::task_index("no_such_task"), b::kTaskCount);
  EXPECT_EQ(b::task_index("dji_lin"), b::kTaskCount);  // a prefix is not a match
}

// BRD-011: the capacities the work bounds are derived from are the components' own.
TEST(Boards, WorkBoundCapacitiesMatchTheirComponents) {
  namespace klt = imitfilm::klt;
  const klt::TrackConfig tc;
  const klt::KltParams kp;
  EXPECT_EQ(b::work::kGridCells, static_cast<std::uint32_t>(klt::kGridCells));
  EXPECT_EQ(b::work::kTracksPerCell, static_cast<std::uint32_t>(tc.max_per_cell));
  EXPECT_EQ(b::work::kPyramidLevelsAboveBase, static_cast<std::uint32_t>(kp.levels));
  EXPECT_EQ(b::work::kSubjectPoints, static_cast<std::uint32_t>(imitfilm::film::SubjectTracker::kMaxTracked));
  EXPECT_EQ(b::work::kDjiBaud, imitfilm::hal::serial::kDefaultBaud);
  EXPECT_EQ(b::work::kHealth, rt::kMaxTasks + rt::kMaxGroups);
  EXPECT_LE(b::kTaskCount, rt::kMaxTasks);
}

// BRD-012: the work bounds, recomputed here from the design's sizes.
TEST(Boards, WorkBoundsRecomputed) {
  EXPECT_EQ(b::work::kDjiLink, 2u * (230400u / 10u / 100u));
  EXPECT_EQ(b::work::kCanLink, 1'000'000u / 100u / 75u);
  EXPECT_EQ(b::work::kKltMotionField, 2u * 8u * 8u * 16u);
  EXPECT_EQ(b::work::kSubjectTrack, 2u * (144u + 16u));  // the 12 x 12 grid and the background ring
  // LSTM: 4 gates x hidden x (in + hidden) per step, 8 steps; 128->64 and 6->32.
  EXPECT_EQ(b::work::kSnippetEncoders, 8u * (4u * 64u * (128u + 64u) + 4u * 32u * (6u + 32u)));
  EXPECT_EQ(b::work::kSnippetEncoders, 432'128u);
  // Live style over 16 snippets: LSTM 32->32 and 64->64, attention (score + sum), classifier 96->5.
  EXPECT_EQ(b::work::kLiveStyle, 16u * (4u * 32u * 64u + 4u * 64u * 128u + 2u * 96u) + 96u * 5u);
  EXPECT_EQ(b::work::kSnippetEmbed, b::work::kSnippetEncoders + b::work::kLiveStyle);
  EXPECT_EQ(b::work::kActionNetwork, 37'760u);
  EXPECT_EQ(b::work::kCameraFrame, 640u * 480u + 640u * 480u + 320u * 240u + 160u * 120u + 80u * 60u);
  for (std::size_t i = 0; i < b::kTaskCount; ++i) EXPECT_EQ(b::tx2_m100::kTasks[i].work_bound, b::kTaskDefs[i].work_bound);
}

// BRD-020: budget = ceil(work x host cost x factor x margin), recomputed in floating point.
TEST(Boards, BudgetsFollowTheCostModel) {
  const struct {
    const rt::TaskSpec* tasks;
    b::CostModel cost;
  } boards[] = {{b::tx2_m100::kTasks.data(), b::tx2_m100::kCostModel}, {b::host_sim::kTasks.data(), b::host_sim::kCostModel}};
  for (const auto& bd : boards) {
    for (std::size_t i = 0; i < b::kTaskCount; ++i) {
      const b::TaskDef& t = b::kTaskDefs[i];
      const double us = static_cast<double>(t.work_bound) * static_cast<double>(t.host_ps_per_unit) * 1e-6 *
                        bd.cost.factor_num / bd.cost.factor_den * bd.cost.margin_num / bd.cost.margin_den;
      const double expect = std::max(1.0, std::ceil(us - 1e-9));
      EXPECT_NEAR(static_cast<double>(bd.tasks[i].budget_us), expect, 1.0) << t.name;
      EXPECT_GE(static_cast<double>(bd.tasks[i].budget_us), us - 1e-9) << t.name;
    }
  }
  // The TX2 costs 5x the host: every TX2 budget is about 5x the host-sim one.
  EXPECT_EQ(b::tx2_m100::kCostModel.factor_num, 5u);
  for (std::size_t i = 0; i < b::kTaskCount; ++i) {
    EXPECT_GE(b::tx2_m100::kTasks[i].budget_us + 5, 5 * b::host_sim::kTasks[i].budget_us - 5) << b::kTaskDefs[i].name;
  }
}

// BRD-021: both tables pass the rate-monotonic analysis; and the analysis does fail once the
// board is assumed twice as slow (so the check is not vacuous).
TEST(Boards, TablesAreSchedulableAndTheCheckCanFail) {
  EXPECT_TRUE(rt::check_schedule(b::tx2_m100::kSchedule).ok());
  EXPECT_TRUE(rt::check_schedule(b::host_sim::kSchedule).ok());
  const b::CostModel slower{10, 1, 3, 2};
  static const auto tasks = b::make_task_specs(slower);
  const rt::ScheduleTable t{b::kBasePeriodUs, b::tx2_m100::kGroups, b::kGroupCount, tasks.data(), b::kTaskCount,
                            b::tx2_m100::kDispatcherBudgetUs};
  const rt::ScheduleCheck c = rt::check_schedule(t);
  EXPECT_FALSE(c.ok());
  EXPECT_TRUE(c.problem == rt::ScheduleProblem::kBudgetExceedsPeriod ||
              c.problem == rt::ScheduleProblem::kResponseTimeExceedsPeriod)
      << rt::to_string(c.problem);
  EXPECT_LT(c.index, b::kGroupCount);
  EXPECT_GT(c.value_us, c.limit_us);
}

}  // namespace
