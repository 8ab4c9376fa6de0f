#pragma once
// One closed-loop imitation flight on the host-sim board (tools/imitation/README.md): the flight
// core's FilmApp on the virtual-time executor, talking OSDK over a pseudo-terminal to the simulated
// M100 (sim/flight_controller + sim/closed_loop DroneVehicle), its camera rendered by the simulator
// from where the aircraft and gimbal really are, its detector port fed by the simulated detector,
// its CAN bus carrying the simulated rangefinder. Between base ticks the world advances 10 ms; every
// input and output of the runtime goes to the flight log, so the flight replays bit for bit.
// Host only.

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "film/app/film_app.hpp"
#include "sim/geometry/camera.hpp"
#include "sim/geometry/style.hpp"
#include "sim/groundtruth/frame_truth.hpp"

namespace imitfilm::imitation {

// Faults injected through the simulator and the link (the fault matrix of DESIGN.md section 7).
enum class FaultKind : std::uint8_t {
  kSubjectHidden,    // the detector sees no subject for duration_s (as behind a wall)
  kTelemetrySilent,  // the flight controller sends nothing for duration_s
  kDisconnect,       // the pty hangs up; a new one comes back after duration_s
  kAuthorityTaken,   // push 0x02/0x01
  kRcModeP,          // the RC mode switch leaves F (the FC takes authority away too)
  kBatteryLow,       // the battery reads 15 %
  kOperatorEnd,
  kOperatorResume,
  kCorruptBytes,     // each byte from the FC corrupted with probability `amount` for duration_s
  kDropBytes,        // each byte from the FC dropped with probability `amount` for duration_s
};
const char* to_string(FaultKind k);

struct FaultEvent {
  FaultKind kind = FaultKind::kSubjectHidden;
  double at_s = 0.0;
  double duration_s = 0.0;
  double amount = 0.0;
};

struct FlightSetup {
  std::vector<std::uint8_t> style_file;  // the raw style file (its own CRC inside)
  std::uint64_t scene_seed = 1;
  std::string log_path;                  // empty: no flight log
  std::vector<FaultEvent> faults;
  // Vision overrun injection (film::app::FilmConfig): task index, every N jobs, cost.
  std::uint32_t inject_task = 0xFFFFFFFFu;
  std::uint32_t inject_every = 0;
  std::uint32_t inject_cost_us = 0;
  double framing_gain = 0.5;
  // Where the operator puts the drone: true (default) composes the first frame like the demo's
  // (the subject at the demo's framing distance, seen from the demo's side: the style file's
  // start_orient and framing_s); false: the scene's neutral start (sim/closed_loop).
  bool match_demo_start = true;
  // Substitute action networks (film::app::ActionNetOverride): quantised action blobs, one for every
  // segment of the style file or one for all; empty: the shipped action network. The scratch
  // baseline of `imitfilm closed-loop` (models/trainer/scratch.hpp) flies this way.
  std::vector<std::vector<std::uint8_t>> action_override;
  double max_flight_s = 0.0;             // 0: the style file's duration + 6 s
  bool keep_frames = true;               // captured frames in the result
  bool seal_allocations = false;         // count flight-code allocations after init
  std::function<void(double t_s, double total_s)> progress;  // called once per simulated second
};

// One sample per vision frame.
struct FlightSample {
  double t_s = 0.0;
  sim::CameraPose camera{};          // where the frame was taken (world ENU)
  Eigen::Vector3d subject_m = Eigen::Vector3d::Zero();  // true subject feet (world)
  film::SafetyState safety = film::SafetyState::kActive;
  film::app::LinkPhase phase = film::app::LinkPhase::kActivating;
  int segment = 0;
  bool subject_visible = false;      // the runtime's view
  bool have_live_style = false;
  std::array<float, 5> live_probability{};
  std::array<float, 7> action{};     // the action being imitated (network output, sanitised)
  bool mission_done = false;
};

struct SafetyTransition {
  double t_s = 0.0;
  film::SafetyState state = film::SafetyState::kActive;
  film::SafetyReason reason = film::SafetyReason::kNone;
};

struct FlightResult {
  bool ok = false;
  std::string error;
  std::vector<FlightSample> samples;
  std::vector<cv::Mat> frames;                 // captured luma (when keep_frames)
  std::vector<sim::FrameTruth> truths;         // ground truth of each captured frame, from the flown track
  std::vector<sim::Style> frame_styles;        // the demo segment's style being imitated at each frame
  std::vector<SafetyTransition> transitions;
  film::app::FilmStats stats{};
  film::SafetyState final_state = film::SafetyState::kActive;
  film::app::LinkPhase final_phase = film::app::LinkPhase::kActivating;
  std::uint64_t ticks = 0;
  std::uint64_t deadline_misses = 0;
  std::uint64_t work_bound_exceeded = 0;
  std::uint64_t budget_overruns = 0;
  std::array<std::uint32_t, film::app::kFilmTaskCount> max_work{};
  std::uint64_t digest = 0;
  std::uint64_t flight_allocations = 0;        // after init, inside flight code (seal_allocations)
  bool allocation_hooks = false;
  std::vector<double> vision_tick_us;          // wall time of base ticks that released a vision job
  std::vector<double> control_tick_us;         // ... of the other ticks that released a control job
  double flight_s = 0.0;                       // simulated
  double wall_s = 0.0;
  double segments_s = 0.0;                     // the style file's total duration
  std::uint64_t fc_setpoints = 0;              // setpoints the flight controller applied
  // Steps after which bytes written to the pty were still not readable at the other end after
  // 2 s: 0 in a flight that repeats bit for bit (a non-zero count means the machine starved the
  // pty's delivery and the flight may differ from a rerun).
  std::uint64_t pty_delivery_timeouts = 0;
};

FlightResult fly(const FlightSetup& setup);

// Points `o` at the blobs (not copied: they must outlive its use). False when there are more than
// film::kMaxSegments of them.
bool make_action_override(const std::vector<std::vector<std::uint8_t>>& blobs, film::app::ActionNetOverride& o);

// The film app as registered for replay ("film" in the flight log), on the host-sim table.
void register_film_app();
film::app::FilmApp& film_app();

}  // namespace imitfilm::imitation
