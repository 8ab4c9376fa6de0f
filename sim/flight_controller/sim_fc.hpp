#pragma once
// A simulated Matrice 100 flight controller on the far end of a pseudo-terminal, speaking the OSDK
// protocol through the flight core's own codec (hal/dji). It answers version, activation,
// broadcast-rate and control-authority requests, applies setpoints and gimbal commands to a
// Vehicle while the runtime holds authority, pushes telemetry at the configured broadcast rates
// (one push per 100 Hz tick with the presence flag of the items due), and pushes 0x02/0x01 when
// authority is taken away (RC leaves F mode, or take_authority_away()).
// Faults: dropped / corrupted / delayed output bytes, silence, disconnect and reconnect.
// Driven by step(now_us) on a virtual clock; single-threaded. Host only.

#include <cstdint>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include "hal/dji/messages.hpp"
#include "hal/dji/parser.hpp"
#include "hal/dji/telemetry.hpp"
#include "sim/flight_controller/pty_endpoint.hpp"
#include "sim/flight_controller/vehicle.hpp"

namespace imitfilm::sim::fc {

// ACK code this simulator returns to authority requests before activation. Assumption (OSDK
// 3.x's "no authorization" common ACK); the runtime only needs it to differ from kObtained.
inline constexpr std::uint16_t kAckNotActivated = 0xFF01;

struct FcFaults {
  double drop_byte_probability = 0.0;     // each output byte independently
  double corrupt_byte_probability = 0.0;  // each output byte xor a random non-zero value
  std::uint32_t delay_us = 0;             // every output byte leaves this much later
  bool silent = false;                    // send nothing at all (reads and applies still)
};

struct SimFcConfig {
  std::uint32_t expected_app_id = 0;  // 0: any app id activates
  std::int16_t rc_mode = hal::dji::kRcModeF;
  // Before a 0x00/0x10 request: every M100 item at 10 Hz (a stand-in for the Assistant setting).
  hal::dji::RateCode default_rate = hal::dji::RateCode::k10Hz;
  std::uint32_t seed = 1;
  double home_latitude_rad = 0.6981317;   // 40 deg N
  double home_longitude_rad = 2.0943951;  // 120 deg E
};

struct SimFcStats {
  std::uint64_t frames_in = 0, rejected_spans_in = 0;
  std::uint64_t setpoints_applied = 0, setpoints_ignored = 0;  // ignored: no authority
  std::uint64_t gimbal_commands = 0;
  std::uint64_t telemetry_pushes = 0, acks_sent = 0, authority_lost_pushes = 0;
  std::uint64_t bytes_out = 0, bytes_dropped = 0, bytes_corrupted = 0;
  std::uint64_t last_setpoint_us = 0;
  hal::dji::Setpoint last_setpoint{};
};

class SimFlightController {
 public:
  SimFlightController(Vehicle& vehicle, const SimFcConfig& config = SimFcConfig{});

  // Creates the pty (and the symlink at link_path when given). False: see error().
  bool open(const std::string& link_path = {});
  const std::string& device_path() const { return pty_.device_path(); }
  const std::string& error() const { return pty_.error(); }

  // Reads and answers what arrived, advances the vehicle, pushes telemetry due at now_us,
  // writes output whose delay has passed.
  void step(std::uint64_t now_us);

  // Faults and RC.
  FcFaults& faults() { return faults_; }
  void set_rc_mode(std::int16_t mode, std::uint64_t now_us);  // leaving F with authority: push 0x02/0x01
  void take_authority_away(std::uint64_t now_us);
  void disconnect();  // hang up the pty and remove the symlink
  bool reconnect();   // a new pty behind the same symlink

  bool activated() const { return activated_; }
  bool has_authority() const { return authority_; }
  std::uint32_t rate_hz(unsigned item) const;
  const SimFcStats& stats() const { return stats_; }
  bool wait_readable(int timeout_ms) { return pty_.wait_readable(timeout_ms); }
  // The pty's two ends (PtyEndpoint): bytes the runtime has yet to read, bytes the FC has yet to
  // read, and waits until at least n are there.
  const PtyEndpoint& pty() const { return pty_; }
  // Output bytes written to the pty during the last step().
  std::size_t bytes_written_last_step() const { return written_last_step_; }

 private:
  void handle(const hal::dji::FrameView& f, std::uint64_t now_us);
  void send_ack(const hal::dji::FrameHeader& req, const std::uint8_t* data, std::size_t n, std::uint64_t now_us);
  void send_simple_ack(const hal::dji::FrameHeader& req, std::uint16_t code, std::uint64_t now_us);
  template <class T>
  void push(const T& m, std::uint64_t now_us);
  void emit(const std::uint8_t* frame, std::size_t n, std::uint64_t now_us);
  void push_telemetry(std::uint64_t now_us);
  hal::dji::Telemetry make_telemetry(std::uint16_t present, std::uint64_t now_us) const;

  Vehicle& vehicle_;
  SimFcConfig config_;
  FcFaults faults_;
  PtyEndpoint pty_;
  std::string link_path_;
  hal::dji::StreamParser parser_;
  hal::dji::RateCode rates_[hal::dji::BroadcastRates::kItems];
  std::mt19937 rng_;
  std::deque<std::pair<std::uint64_t, std::uint8_t>> out_;  // (release time, byte)
  std::uint16_t seq_ = 0;
  std::uint64_t next_tick_us_ = 0;
  std::uint64_t tick_ = 0;
  bool started_ = false;
  bool activated_ = false;
  bool authority_ = false;
  std::int16_t rc_mode_;
  std::size_t written_last_step_ = 0;
  SimFcStats stats_;
};

}  // namespace imitfilm::sim::fc
