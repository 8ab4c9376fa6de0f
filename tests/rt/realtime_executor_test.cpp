// RT-060..RT-062 the real-time executor on this machine's clock: an injected budget overrun and a
// group that misses its deadline are detected within one period, and the other groups keep their
// rates. Timing facts are checked only as detection bounds and release counts, never as speeds.
#include <gtest/gtest.h>

#include <atomic>
#include <vector>

#include "rt/clock.hpp"
#include "rt/log_writer.hpp"
#include "rt/realtime_executor.hpp"
#include "rt/synthetic/synthetic_app.hpp"

namespace imitfilm::rt {
namespace {

class TimedListener final : public RtEventListener {
 public:
  void on_rt_event(RtEvent e, std::uint16_t subject, std::uint32_t count, TimeNs at) override {
    if (n < kMax) seen[n++] = {e, subject, count, at, clock.now_ns()};
  }
  struct Seen {
    RtEvent event;
    std::uint16_t subject;
    std::uint32_t count;
    TimeNs logical_ns;
    TimeNs real_ns;
  };
  static constexpr std::size_t kMax = 256;
  Seen seen[kMax];
  std::size_t n = 0;
  MonotonicClock clock;
};

struct RunResult {
  RtCounters counters;
  TimeNs start_ns = 0;
  bool realtime = false;
};

RunResult run_synthetic(const synthetic::SyntheticConfig& c, std::uint64_t ticks, TimedListener& listener) {
  synthetic::SyntheticTask::spin_real_time = true;
  synthetic::SyntheticApp& app = synthetic::synthetic_app_instance();
  app.configure(c);
  std::vector<std::uint8_t> log_buf(8u << 20);
  MemorySink sink(log_buf.data(), log_buf.size());
  FlightLogWriter writer;
  writer.open(sink, "synthetic");
  constexpr std::size_t kRing = 1u << 18;
  std::vector<std::uint8_t> ring_mem(kRing * 5);
  LogRing rings[5];
  for (std::size_t i = 0; i < 5; ++i) {
    rings[i].init(ring_mem.data() + i * kRing, kRing);
    writer.add_ring(rings[i]);
  }
  RealtimeExecutor ex;
  RealtimeOptions opt;
  opt.quiet = true;
  RunResult r;
  EXPECT_EQ(ex.init(app, &writer, &listener, "host", c.seed, opt), ExecutorStatus::kOk);
  EXPECT_EQ(ex.run(ticks), ExecutorStatus::kOk);
  ex.finish();
  synthetic::SyntheticTask::spin_real_time = false;
  r.counters = ex.counters();
  r.start_ns = ex.start_ns();
  r.realtime = ex.realtime_granted();
  return r;
}

TEST(RealtimeExecutor, RT060_GroupDeadlineMissDetectedWithinOnePeriodOthersKeepRate) {
  synthetic::SyntheticConfig c;
  c.seed = 3;
  c.inject_task = 3;  // vision: 250 ms period
  c.inject_every = 1;
  c.inject_cost_us = 300000;
  TimedListener listener;
  const RunResult r = run_synthetic(c, 150, listener);
  ASSERT_GT(r.counters.deadline_misses[2], 0u);
  // Find the first vision miss: its logical time is the deadline (tick 25 = 250 ms), and the
  // dispatcher must have reported it within one vision period of that deadline in real time.
  const TimedListener::Seen* miss = nullptr;
  for (std::size_t i = 0; i < listener.n; ++i) {
    if (listener.seen[i].event == RtEvent::kDeadlineMiss && listener.seen[i].subject == 2) {
      miss = &listener.seen[i];
      break;
    }
  }
  ASSERT_NE(miss, nullptr);
  EXPECT_EQ(miss->logical_ns, 250 * kNsPerMs);
  const TimeNs real_deadline = r.start_ns + 250 * kNsPerMs;
  EXPECT_LT(miss->real_ns - real_deadline, 250 * kNsPerMs) << "detected too late";
  // The link group kept its 100 Hz: (almost) every release happened and met its deadline.
  // (Bounds leave room for a shared, virtualised CI machine: 5% of releases.)
  EXPECT_GE(r.counters.jobs[0], 142u) << (r.realtime ? "SCHED_FIFO" : "ordinary threads");
  EXPECT_LE(r.counters.deadline_misses[0], 8u);
  EXPECT_GE(r.counters.jobs[1], 71u);
}

TEST(RealtimeExecutor, RT061_BudgetOverrunIsDetectedAndCounted) {
  synthetic::SyntheticConfig c;
  c.seed = 4;
  c.inject_task = 2;  // controller: budget 2 ms, period 20 ms
  c.inject_every = 5;
  c.inject_cost_us = 6000;
  TimedListener listener;
  const RunResult r = run_synthetic(c, 100, listener);
  EXPECT_GE(r.counters.budget_overruns[2], 8u);  // 50 jobs, one in 5 overruns (10)
  EXPECT_LE(r.counters.budget_overruns[2], 12u);
  // 6 ms of a 20 ms period is not a deadline miss: none of the 10 overruns may count as one. Up to 2
  // of the group's 50 releases may still miss when a shared 2-core machine preempts the thread
  // (seen once with a second job running beside the tests), as RT-060 leaves room for.
  EXPECT_LE(r.counters.deadline_misses[1], 2u) << "the budget overruns were counted as deadline misses?";
  bool reported = false;
  for (std::size_t i = 0; i < listener.n; ++i) {
    reported = reported || (listener.seen[i].event == RtEvent::kBudgetOverrun && listener.seen[i].subject == 2);
  }
  EXPECT_TRUE(reported);
}

TEST(RealtimeExecutor, RT062_RefusesAnInfeasibleTableAndAMissingRing) {
  static constexpr RateGroupSpec groups[] = {{"g", 1, 90, 0}};
  static constexpr TaskSpec kBadTasks[] = {{"t", 0, 20000, 1}};
  class App1 final : public App {
   public:
    const char* name() const override { return "bad"; }
    const ScheduleTable& schedule() const override { return table; }
    Task* const* tasks() override { return ts; }
    std::size_t write_config(std::uint8_t*, std::size_t) const override { return 0; }
    bool configure_for_replay(const std::uint8_t*, std::size_t, char*, std::size_t) override { return false; }
    class T final : public Task {
      void run(TaskContext&) override {}
    } t;
    Task* ts[1] = {&t};
    ScheduleTable table{10'000, groups, 1, kBadTasks, 1, 0};
  } app;
  RealtimeExecutor ex;
  RealtimeOptions opt;
  opt.quiet = true;
  EXPECT_EQ(ex.init(app, nullptr, nullptr, "host", 0, opt), ExecutorStatus::kScheduleInfeasible);

  std::vector<std::uint8_t> buf(1 << 16);
  MemorySink sink(buf.data(), buf.size());
  FlightLogWriter writer;
  writer.open(sink, "synthetic");
  synthetic::synthetic_app_instance().configure({});
  EXPECT_EQ(ex.init(synthetic::synthetic_app_instance(), &writer, nullptr, "host", 0, opt), ExecutorStatus::kLogError)
      << "threads must not share a single-producer ring";
}

}  // namespace
}  // namespace imitfilm::rt
