// The budget sheet and its probes (boards/README.md, BRD-030, BRD-031).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "boards/common/budget.hpp"
#include "boards/tools/probe.hpp"
#include "boards/tools/sheet.hpp"
#include "boards/tx2-m100/board.hpp"

namespace b = imitfilm::boards;
namespace rt = imitfilm::rt;

namespace {

std::string print_to_string(const b::BoardInfo& info, const b::probe::Measurement* m, bool& ok) {
  std::FILE* f = std::tmpfile();
  if (f == nullptr) return "";
  ok = b::print_budget_sheet(f, info, m, "test");
  std::string s;
  std::rewind(f);
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) s.append(buf, n);
  std::fclose(f);
  return s;
}

// BRD-031: every task has a line with its budget, every group its response time, and the result.
TEST(BudgetSheet, PrintsEveryTaskGroupAndTheResult) {
  bool ok = false;
  const std::string s = print_to_string(b::tx2_m100::info(), nullptr, ok);
  EXPECT_TRUE(ok);
  for (std::size_t i = 0; i < b::kTaskCount; ++i) {
    EXPECT_NE(s.find(b::kTaskDefs[i].name), std::string::npos) << b::kTaskDefs[i].name;
    EXPECT_NE(s.find(std::to_string(b::tx2_m100::kTasks[i].budget_us)), std::string::npos);
  }
  const rt::ScheduleCheck c = rt::check_schedule(b::tx2_m100::kSchedule);
  ASSERT_TRUE(c.ok());
  for (std::size_t g = 0; g < b::kGroupCount; ++g) {
    EXPECT_NE(s.find(std::to_string(c.response_us[g])), std::string::npos) << "group " << g;
  }
  EXPECT_NE(s.find("not measured"), std::string::npos);
  EXPECT_NE(s.find("check_schedule): YES"), std::string::npos);
}

// BRD-031: an unschedulable table is reported as such, naming the group, and returns false.
TEST(BudgetSheet, ReportsAnUnschedulableTable) {
  static const auto tasks = b::make_task_specs(b::CostModel{10, 1, 3, 2});
  static const rt::ScheduleTable table{b::kBasePeriodUs, b::tx2_m100::kGroups, b::kGroupCount, tasks.data(),
                                       b::kTaskCount, b::tx2_m100::kDispatcherBudgetUs};
  b::BoardInfo info = b::tx2_m100::info();
  info.schedule = &table;
  bool ok = true;
  const std::string s = print_to_string(info, nullptr, ok);
  EXPECT_FALSE(ok);
  EXPECT_NE(s.find("check_schedule): NO"), std::string::npos);
  EXPECT_NE(s.find("vision"), std::string::npos);
}

// BRD-030: the probes run the real kernels on inputs that reach the work bounds, and every task of
// the table has a probe (none is "not measured").
TEST(BudgetSheet, ProbesMeasureTheRealKernelsAtTheirBounds) {
  const b::probe::Measurement klt = b::probe::measure(b::kKltMotionFieldTask, 1);
  ASSERT_TRUE(klt.measured) << klt.what;
  // The synthetic frame seeds (nearly) all 1024 background tracks.
  EXPECT_GE(klt.work_done, 2000u);
  EXPECT_LE(klt.work_done, b::work::kKltMotionField);
  EXPECT_GT(klt.median_us, 0.0);
  for (std::size_t t = 0; t < b::kTaskCount; ++t) {
    const b::probe::Measurement m = b::probe::measure(t, 1);
    EXPECT_TRUE(m.measured) << b::kTaskDefs[t].name << ": " << m.what;
    EXPECT_GT(m.work_done, 0u) << b::kTaskDefs[t].name << ": " << m.what;
    EXPECT_LE(m.work_done, b::kTaskDefs[t].work_bound) << b::kTaskDefs[t].name;
    EXPECT_GT(m.median_us, 0.0) << b::kTaskDefs[t].name;
    EXPECT_EQ(std::string(m.what).find("not measured"), std::string::npos) << b::kTaskDefs[t].name;
  }
}

// BRD-030: the film/app task probes do one job's work as the task counts it in add_work()
// (film/app/*.cpp): can_link one unit per frame up to the bus bound, state_estimate 64,
// tracking_control 2, safety_supervisor 16, camera_motion 2 x 864 with the filter initialised,
// health one record.
TEST(BudgetSheet, FilmTaskProbesCountWorkAsTheTasksDo) {
  const struct {
    std::size_t task;
    std::uint32_t units;
  } expect[] = {{b::kCanLinkTask, b::work::kCanLink},   {b::kStateEstimateTask, 64},
                {b::kTrackingControlTask, 2},          {b::kSafetySupervisorTask, b::work::kSafetyChecks},
                {b::kCameraMotionTask, b::work::kCameraMotion}, {b::kHealthTask, 1}};
  for (const auto& e : expect) {
    const b::probe::Measurement m = b::probe::measure(e.task, 3);
    ASSERT_TRUE(m.measured) << b::kTaskDefs[e.task].name << ": " << m.what;
    EXPECT_EQ(m.work_done, e.units) << b::kTaskDefs[e.task].name << ": " << m.what;
    EXPECT_GE(m.max_us, m.median_us) << b::kTaskDefs[e.task].name;
  }
}

// BRD-030: with every probe's measurement the sheet has no "not measured" line, and every task's
// documented host cost is a measured one.
TEST(BudgetSheet, EveryTaskIsMeasured) {
  static b::probe::Measurement m[b::kTaskCount];
  for (std::size_t t = 0; t < b::kTaskCount; ++t) m[t] = b::probe::measure(t, 1);
  bool ok = false;
  const std::string s = print_to_string(b::tx2_m100::info(), m, ok);
  EXPECT_TRUE(ok);
  EXPECT_EQ(s.find("not measured"), std::string::npos) << s;
  for (std::size_t t = 0; t < b::kTaskCount; ++t) {
    EXPECT_EQ(b::kTaskDefs[t].cost_source, b::CostSource::kMeasured) << b::kTaskDefs[t].name;
  }
}

}  // namespace
