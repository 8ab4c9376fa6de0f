// SER-001..007 on a real pseudo-terminal (host only): raw 8N1 (every byte value passes unchanged,
// no echo), non-blocking reads, clear errors, the device vanishing and returning, and reconnect
// attempts that cost well under 5% of a core.
#include <gtest/gtest.h>

#include <errno.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "hal/serial/serial_link.hpp"
#include "hal/serial/serial_port.hpp"
#include "sim/flight_controller/pty_endpoint.hpp"

namespace ser = imitfilm::hal::serial;
using imitfilm::hal::IoStatus;
using imitfilm::sim::fc::PtyEndpoint;

namespace {
std::string temp_link(const char* tag) {
  return std::string("/tmp/imitfilm-ser-") + tag + "-" + std::to_string(getpid());
}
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
std::uint64_t mono_us() { return static_cast<std::uint64_t>(mono_s() * 1e6); }
}  // namespace

TEST(SerialPort, RawModeAllByteValuesBothWays) {  // SER-001, SER-002
  PtyEndpoint pty;
  ASSERT_TRUE(pty.open()) << pty.error();
  ser::SerialPort port;
  ASSERT_EQ(port.open(pty.slave_path().c_str()), ser::SerialStatus::kOk);
  termios tio{};
  ASSERT_EQ(tcgetattr(port.fd(), &tio), 0);
  EXPECT_EQ(cfgetospeed(&tio), static_cast<speed_t>(B230400));
  EXPECT_EQ(tio.c_lflag & (ICANON | ECHO | ISIG), 0u);
  EXPECT_EQ(tio.c_cflag & CSIZE, static_cast<tcflag_t>(CS8));
  // Nothing there: would block, immediately.
  std::uint8_t buf[600];
  EXPECT_EQ(port.read(buf, sizeof buf).status, IoStatus::kWouldBlock);
  std::uint8_t all[512];
  for (int i = 0; i < 512; ++i) all[i] = static_cast<std::uint8_t>(i);  // includes 0x11/0x13, CR, LF, ^C
  ASSERT_EQ(pty.write(all, sizeof all), sizeof all);
  std::vector<std::uint8_t> got;
  for (int tries = 0; tries < 100 && got.size() < sizeof all; ++tries) {
    port.wait_readable(20);
    const auto r = port.read(buf, sizeof buf);
    if (r.status == IoStatus::kOk) got.insert(got.end(), buf, buf + r.bytes);
  }
  ASSERT_EQ(got.size(), sizeof all);
  EXPECT_EQ(std::memcmp(got.data(), all, sizeof all), 0);
  // And back, with no echo on the master side beyond what we wrote.
  ASSERT_EQ(port.write(all, sizeof all).bytes, sizeof all);
  got.clear();
  for (int tries = 0; tries < 100 && got.size() < sizeof all; ++tries) {
    pty.wait_readable(20);
    const std::size_t n = pty.read(buf, sizeof buf);
    got.insert(got.end(), buf, buf + n);
  }
  ASSERT_EQ(got.size(), sizeof all);
  EXPECT_EQ(std::memcmp(got.data(), all, sizeof all), 0);
}

// SER-008: the simulator's end counts what is queued at each end of the pty, so a lockstep
// harness can wait until a whole write is readable (tools/imitation's flight loop does): a write
// from either side becomes readable in full at the other, reads take it away, waiting for more than
// was written times out, and a closed endpoint has nothing to wait for.
TEST(SerialPort, PtyEndpointCountsWhatEachEndHasYetToRead) {  // SER-008
  PtyEndpoint pty;
  ASSERT_TRUE(pty.open()) << pty.error();
  ser::SerialPort port;
  ASSERT_EQ(port.open(pty.slave_path().c_str()), ser::SerialStatus::kOk);
  EXPECT_EQ(pty.readable_at_slave(), 0u);
  EXPECT_EQ(pty.readable_at_master(), 0u);
  std::uint8_t data[300];
  for (int i = 0; i < 300; ++i) data[i] = static_cast<std::uint8_t>(i * 7);
  ASSERT_EQ(pty.write(data, 300), 300u);
  EXPECT_TRUE(pty.wait_readable_at_slave(300, 2000));
  EXPECT_EQ(pty.readable_at_slave(), 300u);
  EXPECT_FALSE(pty.wait_readable_at_slave(301, 20));
  std::uint8_t buf[512];
  std::size_t got = 0;
  for (int tries = 0; tries < 10 && got < 300; ++tries) {
    const auto r = port.read(buf + got, sizeof buf - got);
    if (r.status == IoStatus::kOk) got += r.bytes;
  }
  EXPECT_EQ(got, 300u);
  EXPECT_EQ(pty.readable_at_slave(), 0u);
  ASSERT_EQ(port.write(data, 120).bytes, 120u);
  EXPECT_TRUE(pty.wait_readable_at_master(120, 2000));
  EXPECT_EQ(pty.readable_at_master(), 120u);
  EXPECT_EQ(pty.read(buf, sizeof buf), 120u);
  EXPECT_EQ(pty.readable_at_master(), 0u);
  pty.close();
  EXPECT_EQ(pty.readable_at_slave(), 0u);
  EXPECT_TRUE(pty.wait_readable_at_master(1, 0));
}

TEST(SerialPort, ClearErrors) {  // SER-003
  ser::SerialPort port;
  EXPECT_EQ(port.open("/dev/imitfilm-no-such-tty"), ser::SerialStatus::kNotFound);
  EXPECT_EQ(port.last_errno(), ENOENT);
  EXPECT_EQ(port.open("/dev/null"), ser::SerialStatus::kNotATty);
  ser::SerialConfig cfg;
  cfg.baud = 12345;
  EXPECT_EQ(port.open("/dev/null", cfg), ser::SerialStatus::kBadBaud);
  EXPECT_STRNE(ser::to_string(ser::SerialStatus::kBusy), "unknown");
}

TEST(SerialPort, HangUpReadsAsClosed) {  // SER-004
  PtyEndpoint pty;
  ASSERT_TRUE(pty.open()) << pty.error();
  ser::SerialPort port;
  ASSERT_EQ(port.open(pty.slave_path().c_str()), ser::SerialStatus::kOk);
  pty.close();
  std::uint8_t b[16];
  const auto r = port.read(b, sizeof b);
  EXPECT_EQ(r.status, IoStatus::kClosed) << imitfilm::hal::to_string(r.status);
  EXPECT_EQ(port.write(nullptr, 0).status, IoStatus::kClosed);
}

TEST(SerialLink, VanishAndReturnWithBackoffUnder5PercentCpu) {  // SER-005, SER-006, SER-007
  const std::string link = temp_link("vanish");
  PtyEndpoint pty;
  ASSERT_TRUE(pty.open(link)) << pty.error();
  ser::SerialLinkConfig cfg;
  cfg.path = link.c_str();
  ser::SerialLink sl(cfg);
  ASSERT_TRUE(sl.poll(mono_us())) << sl.last_error_text();
  pty.close();  // the device vanishes (and its symlink with it)
  std::uint8_t b[64];
  EXPECT_EQ(sl.read(b, sizeof b).status, IoStatus::kClosed);
  std::printf("after hang-up: %s\n", sl.last_error_text());
  EXPECT_NE(std::strstr(sl.last_error_text(), "went away"), nullptr);

  // The reconnect loop as the runtime's link task runs it: poll, then wait for bytes (which
  // sleeps while the device is away). 1.5 s of real time, measured in thread CPU time.
  const double wall0 = mono_s(), cpu0 = thread_cpu_s();
  std::uint64_t polls = 0;
  while (mono_s() - wall0 < 1.5) {
    sl.poll(mono_us());
    sl.read(b, sizeof b);
    sl.wait_readable(10);
    ++polls;
  }
  const double wall = mono_s() - wall0, cpu = thread_cpu_s() - cpu0;
  const double cpu_percent = 100.0 * cpu / wall;
  std::printf("reconnect loop: %.3f s wall, %.6f s CPU = %.3f%% of a core; %llu polls, %llu open attempts; %s\n",
              wall, cpu, cpu_percent, static_cast<unsigned long long>(polls),
              static_cast<unsigned long long>(sl.stats().open_attempts), sl.last_error_text());
  RecordProperty("reconnect_cpu_percent_x1000", static_cast<int>(cpu_percent * 1000));
  EXPECT_LT(cpu_percent, 5.0);
  // Backoff 50, 100, 200, 400, 800 ms: about 5 attempts in 1.5 s, not one per poll.
  EXPECT_GE(sl.stats().open_attempts, 3u);
  EXPECT_LE(sl.stats().open_attempts, 7u);
  EXPECT_NE(std::strstr(sl.last_error_text(), "device not found"), nullptr);

  // The device returns behind the same path: reopened within the current backoff (<= 2 s).
  ASSERT_TRUE(pty.open(link)) << pty.error();
  const double t0 = mono_s();
  bool reopened = false;
  while (mono_s() - t0 < 3.0 && !reopened) {
    reopened = sl.poll(mono_us());
    if (!reopened) sl.wait_readable(10);
  }
  EXPECT_TRUE(reopened);
  EXPECT_EQ(sl.stats().opens, 2u);
  const std::uint8_t hello[] = {0xAA, 0x55};
  ASSERT_EQ(pty.write(hello, 2), 2u);
  sl.wait_readable(100);
  const auto r = sl.read(b, sizeof b);
  EXPECT_EQ(r.status, IoStatus::kOk);
  EXPECT_EQ(r.bytes, 2u);
  pty.close();
}

TEST(SerialLink, BackoffScheduleIsExponentialAndCapped) {  // SER-006 (virtual time)
  ser::SerialLinkConfig cfg;
  cfg.path = "/dev/imitfilm-no-such-tty";
  cfg.backoff_initial_us = 50000;
  cfg.backoff_max_us = 400000;
  ser::SerialLink sl(cfg);
  std::vector<std::uint64_t> attempts;
  for (std::uint64_t t = 0; t <= 3000000; t += 1000) {
    const std::uint64_t before = sl.stats().open_attempts;
    sl.poll(t);
    if (sl.stats().open_attempts != before) attempts.push_back(t);
  }
  ASSERT_GE(attempts.size(), 6u);
  EXPECT_EQ(attempts[0], 0u);
  EXPECT_EQ(attempts[1], 50000u);
  EXPECT_EQ(attempts[2], 150000u);
  EXPECT_EQ(attempts[3], 350000u);
  EXPECT_EQ(attempts[4], 750000u);
  EXPECT_EQ(attempts[5], 1150000u);  // capped at 400 ms
}
