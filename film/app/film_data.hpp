#pragma once
// What the filming app's rate groups hand each other (film/app/README.md, "Data flow"). Between
// groups these travel only through rt::LetSlot (published at the producer's deadline, latched at
// the consumer's release); inside a group, tasks run in table order in one job and read what an
// earlier task of the same job wrote. Plain values, fixed size.
//
//   link (100 Hz)    dji_link  -> LinkSnapshot      can_link -> RangeSnapshot
//   control (50 Hz)  state_estimate -> DroneEstimate; tracking_control -> safety_supervisor -> ControlOutput
//   vision (4 Hz)    camera_frame -> subject_track -> klt_motion_field -> snippet_embed -> action_network
//                    -> camera_motion -> VisionOutput
//   health (1 Hz)    statistics of all of the above

#include <cstdint>

#include "film/geometry.hpp"
#include "film/motion/waypoint_planner.hpp"
#include "film/safety/safety_supervisor.hpp"
#include "film/style/segmenter.hpp"
#include "hal/dji/telemetry.hpp"
#include "rt/time.hpp"

namespace imitfilm::film::app {

// The link's bring-up with the flight controller (DESIGN.md section 8).
enum class LinkPhase : std::uint8_t {
  kActivating,        // 0x00/0x01 sent until acknowledged
  kSettingRates,      // 0x00/0x10
  kObtainingAuthority,  // 0x01/0x00, retried every second while the RC is not in F mode
  kFlying,            // setpoints and gimbal commands flow
  kReleasing,         // the shot ended: authority released
  kDone,
};
const char* to_string(LinkPhase p);

struct LinkSnapshot {
  LinkPhase phase = LinkPhase::kActivating;
  hal::dji::Telemetry telemetry{};  // latest value of each item (telemetry.present: the newest push's items)
  std::uint16_t seen_items = 0;      // every item any push carried so far (telemetry_bit::*)
  bool have_telemetry = false;
  rt::TimeNs last_telemetry_ns = 0;  // release time of the link job that decoded the newest push
  bool link_up = false;
  bool authority = false;            // obtained and not taken away since
  bool authority_lost = false;       // it was obtained once and then taken away (sticky)
  std::uint32_t telemetry_pushes = 0;
  std::uint32_t setpoints_sent = 0;
  std::uint32_t request_timeouts = 0;
};

struct RangeSnapshot {
  bool valid = false;          // a valid reading within the last second
  float range_m = 0.0f;        // downward rangefinder (DroneCAN 1050)
  rt::TimeNs at_ns = 0;
  std::uint32_t measurements = 0;
  std::uint32_t frames = 0;
};

struct DroneEstimate {
  bool valid = false;               // a position fix has been seen (the home point is set)
  Vec3 position_m{};                // local ENU, origin at the first fix, z = height above home ground
  Vec3 velocity_m_s{};
  double yaw_rad = 0.0;             // ENU, counter-clockwise from East
  double yaw_rate_rad_s = 0.0;
  double gimbal_pitch_rad = 0.0;    // absolute, positive up
  double battery_percent = 100.0;
  bool rc_in_f_mode = true;
  bool authority_lost = false;
  bool flying = false;              // the link is in LinkPhase::kFlying
  rt::TimeNs last_telemetry_ns = 0;
  bool range_valid = false;
  double range_m = 0.0;
};

struct VisionOutput {
  std::uint64_t frames = 0;
  rt::TimeNs frame_ns = 0;            // release time of the job that took the frame
  bool subject_visible = false;
  rt::TimeNs subject_last_seen_ns = 0;
  bool have_subject = false;          // the filter has a position
  Vec3 subject_feet_m{};
  Vec3 subject_velocity_m_s{};
  bool have_waypoint = false;
  Waypoint waypoint{};
  Action action{};                    // the action being imitated (the network's latest output)
  std::uint8_t segment = 0;           // the style file's segment being imitated
  bool mission_done = false;          // every segment flown for its demo duration
  bool have_live_style = false;
  float live_probability[kNumStyles] = {};  // the style network on the flight's own snippets
  std::uint32_t snippets = 0;
  // Counters for the health group (it may read other groups only through LET slots).
  std::uint32_t frames_failed = 0, detections = 0, actions = 0;
  std::uint32_t live_agree = 0, live_total = 0;
};

struct ControlOutput {
  SafeCommand command{};
  std::uint64_t sequence = 0;   // control jobs so far
  double gimbal_pitch_rate_rad_s = 0.0;
  std::uint32_t vision_misses_max = 0;  // most vision deadlines missed in a row so far
};

}  // namespace imitfilm::film::app
