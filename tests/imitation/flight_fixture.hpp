#pragma once
// Shared set-up of the closed-loop imitation tests (tests/imitation/README.md): a style file made
// from a rendered orbiting demo, temporary folders, and checks every flight must pass (distance to
// the subject, setpoints in the flight log within the limits of DESIGN.md section 7).

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/geometry/style.hpp"
#include "tools/imitation/imitation_flight.hpp"

namespace imitfilm::imitation::testing {

// A fresh folder under /tmp, removed by the caller's remove_tree() (or left for inspection).
std::string make_temp_dir(const char* tag);
void remove_tree(const std::string& dir);

// The message of the std::runtime_error `what()` throws; "" when it does not throw.
template <typename F>
std::string error_of(F what) {
  try {
    what();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// Renders the demo of `style` (`seed`, `demo_s` long, exact Y8 frames) into `dir`, extracts its
// style and returns the style file bytes. With `segment_s` > 0 the first segment alone is kept,
// lasting `segment_s` (re-encoded, so the CRC is right).
std::vector<std::uint8_t> demo_style_file(const std::string& dir, sim::Style style, std::uint64_t seed, double demo_s,
                                          double segment_s = 0.0);
// The orbiting demo of seed 3 (the fault matrix's and the 60 s flight's).
std::vector<std::uint8_t> orbiting_style_file(const std::string& dir, double segment_s = 0.0, double demo_s = 12.0);

// "t=4.23 hover (subject lost)\n..." for failure messages.
std::string describe(const FlightResult& r);

// The first transition into `state` at or after `from_s`; nullptr when none.
const SafetyTransition* find_transition(const FlightResult& r, film::SafetyState state, double from_s = 0.0);

// The smallest camera-to-subject-feet distance over the flight's samples (metres).
double min_subject_distance_m(const FlightResult& r);

// Reads every setpoint record of a flight log; counts those outside the limits (non-finite,
// horizontal > 8 m/s, |vertical| > 3 m/s, |yaw rate| > 90 deg/s). `error` is set when the log
// cannot be read.
struct SetpointScan {
  std::uint64_t setpoints = 0;
  std::uint64_t out_of_limits = 0;
  double max_horizontal_m_s = 0.0, max_vertical_m_s = 0.0, max_yaw_deg_s = 0.0;
  std::string first_bad;
  std::string error;
};
SetpointScan scan_setpoints(const std::string& log_path);

}  // namespace imitfilm::imitation::testing
