// End to end over a real pseudo-terminal against the simulated M100 flight controller (host only):
// activation, control authority (refused outside F mode), 50 Hz setpoints for 10 s of simulated
// time, 100 Hz telemetry decoded, FC silence -> link lost within 200 ms, authority taken away ->
// its event, pty hang-up -> a clear error, reconnect attempts under 5% of a core, and the link
// working again after the device returns. DJI-E2E-001..006.
//
// Time: both ends run in this one thread on a virtual clock (1 ms steps); the bytes really cross
// the kernel's pty. After a side writes, the test waits (real time, a few microseconds) until the
// other side can read, so that virtual latency stays one step and the run is repeatable.
#include <gtest/gtest.h>

#include <time.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "hal/dji/link.hpp"
#include "hal/dji/messages.hpp"
#include "hal/serial/serial_link.hpp"
#include "sim/flight_controller/sim_fc.hpp"
#include "sim/flight_controller/vehicle.hpp"
#include "tests/hal_dji/pty_fc_rig.hpp"

namespace dji = imitfilm::hal::dji;
namespace fc = imitfilm::sim::fc;

namespace {

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}
double mono_s() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

using Rig = imitfilm::tests::PtyFcRig<fc::KinematicVehicle>;

}  // namespace

TEST(DjiEndToEnd, PtyAgainstSimulatedFlightController) {
  Rig rig{"fc-e2e"};
  ASSERT_TRUE(rig.sim.open(rig.path)) << rig.sim.error();
  rig.step();
  ASSERT_TRUE(rig.serial.is_open()) << rig.serial.last_error_text();

  // DJI-E2E-001 activation and version.
  dji::ActivateRequest act;
  act.app_id = 1234567;
  EXPECT_EQ(rig.request_ack(act), static_cast<std::uint16_t>(dji::ActivateResult::kSuccess));
  EXPECT_TRUE(rig.sim.activated());
  EXPECT_EQ(rig.request_ack(dji::VersionRequest{}), 0);

  // Broadcast rates: attitude, velocity, angular rate, position, gimbal at 100 Hz; RC 10 Hz;
  // the rest 1 Hz.
  dji::BroadcastRates rates;
  for (auto& r : rates.rate) r = dji::RateCode::k1Hz;
  for (unsigned b : {0u, 1u, 3u, 4u, 5u, 8u}) rates.rate[b] = dji::RateCode::k100Hz;
  rates.rate[7] = dji::RateCode::k10Hz;
  for (unsigned b = 12; b < 16; ++b) rates.rate[b] = dji::RateCode::kOff;
  EXPECT_EQ(rig.request_ack(rates), 0);
  EXPECT_EQ(rig.sim.rate_hz(1), 100u);

  // DJI-E2E-002 control authority: refused outside F mode, granted in F mode.
  rig.sim.set_rc_mode(dji::kRcModeP, rig.now_us);
  EXPECT_EQ(rig.request_ack(dji::AuthorityRequest{}), static_cast<std::uint16_t>(dji::AuthorityResult::kRcNotInFMode));
  EXPECT_FALSE(rig.sim.has_authority());
  rig.sim.set_rc_mode(dji::kRcModeF, rig.now_us);
  EXPECT_EQ(rig.request_ack(dji::AuthorityRequest{}), static_cast<std::uint16_t>(dji::AuthorityResult::kObtained));
  ASSERT_TRUE(rig.sim.has_authority());

  // DJI-E2E-003 10 s of 50 Hz setpoints (virtual time), 100 Hz telemetry decoded.
  const std::uint64_t telem0 = rig.link.stats().telemetry_in;
  const std::uint64_t applied0 = rig.sim.stats().setpoints_applied;
  std::uint64_t sent_setpoints = 0;
  std::uint16_t seen_present_union = 0;
  std::uint64_t with_rc = 0;
  std::uint64_t last_telem_count = telem0;
  for (int ms = 0; ms < 10000; ++ms) {
    if (ms % 20 == 0) {
      dji::Setpoint sp;
      sp.flag = dji::setpoint_flag::kVelocityYawRate;
      sp.x = 2.0f;  // north, m/s
      sp.y = -1.0f;
      sp.z = 0.5f;
      sp.yaw = 10.0f;  // deg/s
      ASSERT_EQ(rig.link.send(sp), dji::Status::kOk);
      rig.sent();
      ++sent_setpoints;
    }
    rig.step();
    if (rig.link.stats().telemetry_in != last_telem_count) {
      last_telem_count = rig.link.stats().telemetry_in;
      seen_present_union = static_cast<std::uint16_t>(seen_present_union | rig.link.telemetry().present);
      if (rig.link.telemetry().present & dji::telemetry_bit::kRc) ++with_rc;
    }
  }
  const std::uint64_t telem = rig.link.stats().telemetry_in - telem0;
  const std::uint64_t applied = rig.sim.stats().setpoints_applied - applied0;
  std::printf("10 s simulated: %llu setpoints sent, %llu applied by the FC; %llu telemetry pushes decoded "
              "(%llu with RC); v = (%.3f, %.3f, %.3f) m/s\n",
              static_cast<unsigned long long>(sent_setpoints), static_cast<unsigned long long>(applied),
              static_cast<unsigned long long>(telem), static_cast<unsigned long long>(with_rc),
              static_cast<double>(rig.link.telemetry().velocity_m_s.x),
              static_cast<double>(rig.link.telemetry().velocity_m_s.y),
              static_cast<double>(rig.link.telemetry().velocity_m_s.z));
  EXPECT_EQ(sent_setpoints, 500u);
  EXPECT_EQ(applied, sent_setpoints);
  EXPECT_GE(telem, 995u);
  EXPECT_LE(telem, 1001u);
  EXPECT_GE(with_rc, 99u);
  EXPECT_LE(with_rc, 101u);
  EXPECT_EQ(seen_present_union & 0x0FFF, 0x0FFF);
  EXPECT_NEAR(rig.link.telemetry().velocity_m_s.x, 2.0f, 0.02f);
  EXPECT_NEAR(rig.link.telemetry().velocity_m_s.y, -1.0f, 0.02f);
  EXPECT_NEAR(rig.link.telemetry().velocity_m_s.z, 0.5f, 0.02f);
  EXPECT_EQ(rig.link.telemetry().rc_mode, dji::kRcModeF);
  EXPECT_EQ(rig.link.parser_stats().rejected_spans, 0u);  // a clean pty loses nothing
  EXPECT_TRUE(rig.link.link_up());

  // DJI-E2E-004 FC silence -> link lost within 200 ms.
  rig.events.clear();
  rig.sim.faults().silent = true;
  const std::uint64_t silent_at = rig.now_us;
  dji::LinkEvent ev;
  ASSERT_TRUE(rig.wait_for(dji::LinkEventKind::kLinkLost, 1000, ev));
  std::printf("silence at %.3f s, link lost at %.3f s: %.1f ms after the FC fell silent, %.1f ms after the last push\n",
              static_cast<double>(silent_at) * 1e-6, static_cast<double>(ev.at_us) * 1e-6,
              static_cast<double>(ev.at_us - silent_at) * 1e-3,
              static_cast<double>(ev.at_us - rig.link.last_telemetry_us()) * 1e-3);
  EXPECT_LE(ev.at_us - silent_at, 200000u);
  EXPECT_GE(ev.at_us - rig.link.last_telemetry_us(), 200000u);
  rig.sim.faults().silent = false;
  ASSERT_TRUE(rig.wait_for(dji::LinkEventKind::kLinkUp, 100, ev));

  // DJI-E2E-005 authority taken away: by the RC leaving F mode, and by the FC itself.
  rig.sim.set_rc_mode(dji::kRcModeA, rig.now_us);
  ASSERT_TRUE(rig.wait_for(dji::LinkEventKind::kAuthorityLost, 50, ev));
  EXPECT_EQ(ev.reason, dji::AuthorityLostPush::kAuthorityTakenAway);
  rig.sim.set_rc_mode(dji::kRcModeF, rig.now_us);
  EXPECT_EQ(rig.request_ack(dji::AuthorityRequest{}), static_cast<std::uint16_t>(dji::AuthorityResult::kObtained));
  rig.sim.take_authority_away(rig.now_us);
  ASSERT_TRUE(rig.wait_for(dji::LinkEventKind::kAuthorityLost, 50, ev));
  EXPECT_FALSE(rig.sim.has_authority());

  // Corrupted and dropped bytes for 2 s: the link keeps decoding what is intact.
  rig.sim.faults().corrupt_byte_probability = 0.002;
  rig.sim.faults().drop_byte_probability = 0.002;
  const std::uint64_t t_before = rig.link.stats().telemetry_in;
  for (int ms = 0; ms < 2000; ++ms) rig.step();
  const std::uint64_t t_noisy = rig.link.stats().telemetry_in - t_before;
  std::printf("2 s with 0.2%% corrupted + 0.2%% dropped FC bytes: %llu pushes decoded, %llu rejected spans\n",
              static_cast<unsigned long long>(t_noisy),
              static_cast<unsigned long long>(rig.link.parser_stats().rejected_spans));
  EXPECT_GT(t_noisy, 100u);
  EXPECT_LT(t_noisy, 200u);
  EXPECT_GT(rig.link.parser_stats().rejected_spans, 0u);
  rig.sim.faults() = fc::FcFaults{};

  // DJI-E2E-006 the pty hangs up: a clear error, then reconnect attempts in real time, measured.
  rig.events.clear();
  rig.sim.disconnect();
  ASSERT_TRUE(rig.wait_for(dji::LinkEventKind::kStreamClosed, 20, ev));
  std::printf("stream closed (errno %d): %s\n", ev.error_number, rig.serial.last_error_text());
  EXPECT_NE(std::strstr(rig.serial.last_error_text(), "went away"), nullptr);
  EXPECT_FALSE(rig.serial.is_open());
  const std::uint64_t attempts0 = rig.serial.stats().open_attempts;
  const double wall0 = mono_s(), cpu0 = thread_cpu_s();
  const std::uint64_t base_us = rig.now_us;
  std::uint64_t ticks = 0;
  while (mono_s() - wall0 < 1.2) {  // the runtime's 100 Hz link task while the device is away
    rig.now_us = base_us + static_cast<std::uint64_t>((mono_s() - wall0) * 1e6);
    rig.serial.poll(rig.now_us);
    rig.link.poll(rig.now_us);
    rig.serial.wait_readable(10);
    ++ticks;
  }
  const double wall = mono_s() - wall0, cpu = thread_cpu_s() - cpu0;
  std::printf("reconnect loop over %.2f s: %.5f s CPU = %.3f%% of a core, %llu ticks, %llu open attempts; %s\n",
              wall, cpu, 100.0 * cpu / wall, static_cast<unsigned long long>(ticks),
              static_cast<unsigned long long>(rig.serial.stats().open_attempts - attempts0),
              rig.serial.last_error_text());
  EXPECT_LT(100.0 * cpu / wall, 5.0);
  EXPECT_LE(rig.serial.stats().open_attempts - attempts0, 8u);
  EXPECT_GE(rig.serial.stats().open_attempts - attempts0, 3u);

  // The device returns: reopened within the backoff, and requests work again.
  ASSERT_TRUE(rig.sim.reconnect()) << rig.sim.error();
  rig.now_us += 1000;
  ASSERT_TRUE(rig.wait_for(dji::LinkEventKind::kStreamOpened, 3000, ev));
  EXPECT_EQ(rig.request_ack(dji::VersionRequest{}), 0);
  ASSERT_TRUE(rig.wait_for(dji::LinkEventKind::kLinkUp, 200, ev));
  rig.sim.disconnect();
}
