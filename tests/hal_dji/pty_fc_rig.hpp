#pragma once
// The flight core's DJI link against the simulated M100 flight controller over a real
// pseudo-terminal, both ends stepped in one thread on a virtual clock (1 ms steps). After a side
// writes, the rig waits (real time, a few microseconds) until the other side can read, so that the
// virtual latency stays one step and a run is repeatable. Shared by tests/hal_dji/fc_e2e_test.cpp
// (a kinematic vehicle) and tests/sim_closed_loop/closed_loop_e2e_test.cpp (the simulated drone).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "hal/dji/link.hpp"
#include "hal/serial/serial_link.hpp"
#include "sim/flight_controller/sim_fc.hpp"

namespace imitfilm::tests {

template <class Vehicle>
struct PtyFcRig {
  // `name` makes the pty's path unique to the test (the process id keeps parallel runs apart);
  // `vehicle_args` build the vehicle the simulated FC flies.
  template <class... VehicleArgs>
  explicit PtyFcRig(const std::string& name, VehicleArgs&&... vehicle_args)
      : path("/tmp/imitfilm-" + name + "-" + std::to_string(getpid())), vehicle(std::forward<VehicleArgs>(vehicle_args)...) {}

  std::string path;
  Vehicle vehicle;
  sim::fc::SimFlightController sim{vehicle};
  hal::serial::SerialLinkConfig cfg = [this] {
    hal::serial::SerialLinkConfig c;
    c.path = path.c_str();
    return c;
  }();
  hal::serial::SerialLink serial{cfg};
  hal::dji::DjiLink link{serial};
  std::uint64_t now_us = 0;
  std::vector<hal::dji::LinkEvent> events;

  // One virtual millisecond: FC, then the runtime's link task.
  void step() {
    sim.step(now_us);
    if (sim.bytes_written_last_step() > 0) serial.wait_readable(50);
    serial.poll(now_us);
    link.poll(now_us);
    hal::dji::LinkEvent ev;
    while (link.next_event(ev)) events.push_back(ev);
    now_us += 1000;
  }
  // After the runtime sent something, let it reach the FC before its next step.
  void sent() { sim.wait_readable(50); }

  // Runs until an event of `kind` arrives (or max_ms passes); returns it and drops the events before it.
  bool wait_for(hal::dji::LinkEventKind kind, int max_ms, hal::dji::LinkEvent& out) {
    for (int i = 0; i < max_ms; ++i) {
      step();
      for (std::size_t k = 0; k < events.size(); ++k) {
        if (events[k].kind == kind) {
          out = events[k];
          events.erase(events.begin(), events.begin() + static_cast<long>(k) + 1);
          return true;
        }
      }
    }
    return false;
  }

  // Sends a request, waits up to 500 ms for its ack (of the same command) and returns its result.
  template <class T>
  std::uint16_t request_ack(const T& m) {
    EXPECT_EQ(link.request(m, now_us), hal::dji::Status::kOk);
    sent();
    hal::dji::LinkEvent ev;
    EXPECT_TRUE(wait_for(hal::dji::LinkEventKind::kAck, 500, ev));
    EXPECT_EQ(ev.cmd_set, T::kSet);
    EXPECT_EQ(ev.cmd_id, T::kId);
    return ev.ack_result();
  }
};

}  // namespace imitfilm::tests
