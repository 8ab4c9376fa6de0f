#pragma once
// The filming pipeline's task table as every board shares it (boards/README.md, BRD-010..BRD-013):
// task names and rate groups, and each task's worst-case work bound per job, derived from static
// capacities. Boards differ only in placement (priority, CPU) and in what a unit of work costs.
//
// Capacities are repeated here as named constants, because boards/ may depend on rt and hal only
// (DESIGN.md section 2); tests/boards/board_config_test.cpp checks each against the component
// that owns it (kernels/klt, kernels/qnn, film, hal/dji), so they cannot drift.

#include <cstddef>
#include <cstdint>

namespace imitfilm::boards {

// --- rates (DESIGN.md section 3) -------------------------------------------------------------
inline constexpr std::uint32_t kBaseRateHz = 100;
inline constexpr std::uint32_t kBasePeriodUs = 1'000'000 / kBaseRateHz;  // 10'000
inline constexpr std::uint32_t kLinkDivisor = 1;      // 100 Hz
inline constexpr std::uint32_t kControlDivisor = 2;   // 50 Hz
inline constexpr std::uint32_t kVisionDivisor = 25;   // 4 Hz: the paper's and the models' frame rate
inline constexpr std::uint32_t kHealthDivisor = 100;  // 1 Hz

// Group indices of every board's group table (same order everywhere).
enum GroupIndex : std::uint8_t { kLink = 0, kControl = 1, kVision = 2, kHealth = 3 };
inline constexpr std::size_t kGroupCount = 4;

namespace work {

// --- link ------------------------------------------------------------------------------------
// DJI serial link: 230400 baud 8N1 = 10 bits on the wire per byte, so at most this many bytes can
// arrive (and, full duplex, leave) per 100 Hz tick.
inline constexpr std::uint32_t kDjiBaud = 230400;
inline constexpr std::uint32_t kUartBitsPerByte = 10;  // start + 8 data + stop
inline constexpr std::uint32_t kDjiBytesPerTick = kDjiBaud / kUartBitsPerByte / kBaseRateHz;  // 230
static_assert(kDjiBytesPerTick == 230);
// Unit: bytes parsed or encoded (CRC16 + CRC32 over every byte dominates). rx and tx.
inline constexpr std::uint32_t kDjiLink = 2 * kDjiBytesPerTick;

// CAN at 1 Mbit/s: the bus cannot carry more frames per tick than this, ours included. The shortest
// DroneCAN frame is an extended (29-bit) data frame with one byte (the tail byte): 64 bits of
// framing (SOF, 29-bit id, SRR, IDE, RTR, r1, r0, DLC, CRC 15 + delimiter, ACK 2, EOF 7) + 8 data
// bits + 3 bits of interframe space = 75 bits, before bit stuffing (which only lengthens frames).
inline constexpr std::uint32_t kCanBitrateBps = 1'000'000;
inline constexpr std::uint32_t kCanShortestFrameBits = 64 + 8 + 3;
inline constexpr std::uint32_t kCanFramesPerTick = kCanBitrateBps / kBaseRateHz / kCanShortestFrameBits;  // 133
static_assert(kCanFramesPerTick == 133);
// Unit: frames received or sent.
inline constexpr std::uint32_t kCanLink = kCanFramesPerTick;

// --- control (50 Hz) -------------------------------------------------------------------------
// Telemetry pushes at 100 Hz (broadcast rate code 4), so a 50 Hz job folds in at most 2 samples.
inline constexpr std::uint32_t kTelemetryPerControlJob = kBaseRateHz / (kBaseRateHz / kControlDivisor);  // 2
// A 6-state filter step (predict 2 n^3 + update 2 n^3 multiply-adds, n = 6) per sample.
inline constexpr std::uint32_t kFilterStates = 6;
inline constexpr std::uint32_t kFilterStepMacs = 4 * kFilterStates * kFilterStates * kFilterStates;  // 864
// Unit: multiply-adds.
inline constexpr std::uint32_t kStateEstimate = kTelemetryPerControlJob * kFilterStepMacs;
// Safety supervisor (DESIGN.md section 7): one check per limit for the one setpoint a job emits:
// geofence, altitude min and max, subject distance, overhead clearance, horizontal, vertical and
// yaw rate limits, finiteness, subject lost 1 s and 5 s, telemetry silence, control authority,
// RC mode, battery, missed vision deadlines. Unit: checks.
inline constexpr std::uint32_t kSafetyChecks = 16;
inline constexpr std::uint32_t kSafetySupervisor = kSafetyChecks;
// Tracking control: one velocity/yaw-rate setpoint (flag 0x48) and one gimbal command per job.
// Unit: commands built and queued.
inline constexpr std::uint32_t kTrackingControl = 2;

// --- vision (4 Hz) ---------------------------------------------------------------------------
inline constexpr std::uint32_t kFrameWidth = 640;
inline constexpr std::uint32_t kFrameHeight = 480;
inline constexpr std::uint32_t kFramePixels = kFrameWidth * kFrameHeight;
// The tracker's pyramid: levels 0..3 (KltParams default levels = 3), each a quarter of the last,
// image and Scharr derivatives built on every level.
inline constexpr std::uint32_t kPyramidLevelsAboveBase = 3;
inline constexpr std::uint32_t kPyramidPixels =
    kFramePixels + kFramePixels / 4 + kFramePixels / 16 + kFramePixels / 64;  // 408'000
// camera_frame: luma extraction of the frame plus the pyramid. Unit: pixels.
inline constexpr std::uint32_t kCameraFrame = kFramePixels + kPyramidPixels;
// Background tracks: 8 x 8 cells x 16 per cell (TrackConfig::max_per_cell), each tracked forward
// and backward (forward-backward check). Unit: KLT point tracks.
inline constexpr std::uint32_t kGridCells = 8 * 8;
inline constexpr std::uint32_t kTracksPerCell = 16;
inline constexpr std::uint32_t kBackgroundTracks = kGridCells * kTracksPerCell;  // 1024
inline constexpr std::uint32_t kKltMotionField = 2 * kBackgroundTracks;
// Subject tracker: at most a 12 x 12 grid of points in the box and the 16 of the background ring
// beside it (SubjectTracker::kMaxTracked), forward and backward. Unit: KLT point tracks.
inline constexpr std::uint32_t kSubjectPoints = 12 * 12 + 16;
inline constexpr std::uint32_t kSubjectTrack = 2 * kSubjectPoints;
// Snippet embeddings (DESIGN.md section 5): the two autoencoders' encoders over the 8-frame window,
// background LSTM 128 -> 64 and foreground LSTM 6 -> 32. An LSTM step is 4 gates x hidden x
// (in + hidden) multiply-adds. Unit: multiply-adds.
inline constexpr std::uint32_t kSnippetSteps = 8;
constexpr std::uint32_t lstm_step_macs(std::uint32_t in, std::uint32_t hidden) { return 4 * hidden * (in + hidden); }
inline constexpr std::uint32_t kBgLstmIn = 128, kBgLstmHidden = 64;
inline constexpr std::uint32_t kFgLstmIn = 6, kFgLstmHidden = 32;
inline constexpr std::uint32_t kSnippetEncoders =
    kSnippetSteps * (lstm_step_macs(kBgLstmIn, kBgLstmHidden) + lstm_step_macs(kFgLstmIn, kFgLstmHidden));  // 432'128
// The live self-check (issue 8): the style network over the flight's last kLiveStyleWindow snippet
// embeddings, FG LSTM 32 -> 32 and BG LSTM 64 -> 64 per step, attention pooling (per step and
// branch a hidden-sized score and a hidden-sized weighted sum) and the 96 -> 5 classifier.
inline constexpr std::uint32_t kLiveStyleWindow = 16;
inline constexpr std::uint32_t kStyleFgHidden = 32, kStyleBgHidden = 64;
inline constexpr std::uint32_t kLiveStyle =
    kLiveStyleWindow * (lstm_step_macs(kFgLstmHidden, kStyleFgHidden) + lstm_step_macs(kBgLstmHidden, kStyleBgHidden) +
                        2 * (kStyleFgHidden + kStyleBgHidden)) +
    (kStyleFgHidden + kStyleBgHidden) * 5;  // 658'912
inline constexpr std::uint32_t kSnippetEmbed = kSnippetEncoders + kLiveStyle;
static_assert(kLiveStyle == 658'912);
// Action network: MLP 1 192 -> 128 -> 64 and MLP 2 71 -> 64 -> 7. Unit: multiply-adds.
inline constexpr std::uint32_t kActionNetwork = 192 * 128 + 128 * 64 + 71 * 64 + 64 * 7;  // 37'760
// Camera motion (DESIGN.md section 7): subject localisation and the constant-velocity filter's
// predict and update, and the waypoint solve along the ray: two filter-sized steps. Unit: multiply-adds.
inline constexpr std::uint32_t kCameraMotion = 2 * kFilterStepMacs;

// --- health (1 Hz) ---------------------------------------------------------------------------
// One statistics record per task and per group of the largest table rt accepts (rt::kMaxTasks,
// rt::kMaxGroups). Unit: records summarised and queued to the log.
inline constexpr std::uint32_t kHealth = 64 + 8;

}  // namespace work

// --- the table -------------------------------------------------------------------------------
// How a task's host cost per unit is known.
enum class CostSource : std::uint8_t {
  kMeasured,  // from the real kernels on this host (imitfilm-budget-sheet), value rounded up
  kAssumed,   // the task's code does not exist yet: a stated assumption
};
const char* to_string(CostSource s);

struct TaskDef {
  const char* name;
  std::uint8_t group;
  std::uint32_t work_bound;
  const char* unit;
  // Host (x86-64 build machine, one core, 128-bit SIMD paths) cost of one unit, in picoseconds.
  std::uint64_t host_ps_per_unit;
  CostSource cost_source;
};

// Host costs per unit. "measured": `imitfilm-budget-sheet` on the build machine (AMD EPYC, 2 vCPUs,
// virtualised, shared with other builds), thread CPU time, median of 31 repetitions, SSE4.1 paths
// (128-bit, as NEON), then rounded up; the sheet prints today's measurement next to them and flags
// a task whose measurement exceeds its documented cost. The sub-microsecond tasks (control, camera
// motion, health) are timed over 256-4096 consecutive jobs per repetition and divided (see
// boards/tools/probe.cpp). "assumed": the task's code does not exist yet (no task is, today).
namespace host_cost_ps {
// measured 4.6 ns/byte (StreamParser on 455 B of frames, 2.1 us, timer overhead included); the
// rest is headroom for the read() and write() system calls of a tick (assumed <= 10 us each),
// which the byte count does not see.
inline constexpr std::uint64_t kDjiByte = 50'000;
// measured 1.32-1.40 us per frame (133 RangeMeasurement frames, 44 three-frame transfers: one
// read() system call per frame from a pipe standing in for SocketCAN's recvmsg(), plus
// dronecan::Reassembler::accept and decode; 176-187 us a job); the system call is about 1.2 us of
// it, reassembly and decode about 0.1 us. 1.45x headroom for the CAN stack and the timestamp cmsg.
inline constexpr std::uint64_t kCanFrame = 2'000'000;
// measured 0.96-1.1 ns per unit: StateEstimateTask::run's arithmetic on a full telemetry snapshot
// (ENU fix with rt::det::cos, enu_yaw_from_dji_quaternion, frame changes, copies) took 62-70 ns a
// job, which the task counts as 64 units (kEstimateMacs). Rounded up 2x.
inline constexpr std::uint64_t kEstimateUnit = 2'000;
// measured 3.3-6.0 ns per command: film::track_waypoint, 7-12 ns a job of 2 units (the DJI frames
// are built, CRC'd and queued by dji_link, whose bytes are its own work). Rounded up to 10 ns.
inline constexpr std::uint64_t kCommand = 10'000;
// measured 10.4-11.4 ns per check: film::SafetySupervisor::step with the speed, vertical and yaw
// limits acting, plus the 28-byte state record emitted into a flight-log ring: 167-182 ns a job of
// 16 checks. Rounded up to 20 ns.
inline constexpr std::uint64_t kSafetyCheck = 20'000;
// measured 0.49 ns per unit: localise_subject, SubjectKalman::update and predict,
// OrientationEstimator::update, plan_next_waypoint and the vision record emitted, 831-850 ns a job
// of 2 x 864 units. Rounded up 2x.
inline constexpr std::uint64_t kCameraMotionMac = 1'000;
// measured 0.82 ns/pixel (YUYV->luma + pyramid with derivatives, 585-597 us); V4L2 dequeue not included.
inline constexpr std::uint64_t kFramePixel = 2'000;
// measured 4.9-5.2 us per point track in TrackManager::step (2046 point tracks: 1023 tracks fwd+bwd,
// window 21, 3 levels, up to 30 iterations, plus refill; 10.0-10.7 ms) and 4.5 us in the subject
// tracker's grid (1.28-1.31 ms): one figure for both with 1.5x headroom, as a point's iteration
// count depends on its texture.
inline constexpr std::uint64_t kPointTrack = 8'000'000;
// measured 0.11 ns per MAC (qnn::Lstm, gates included: 46 us) and 0.09 ns (qnn::FullyConnected: 3.4 us).
inline constexpr std::uint64_t kInt8Mac = 250;
// measured 215-237 ns per record: HealthTask::run's 48-byte statistics record packed from the LET
// snapshots and emitted into a flight-log ring (one record a job). Rounded up to 0.5 us.
inline constexpr std::uint64_t kHealthRecord = 500'000;
}  // namespace host_cost_ps

inline constexpr TaskDef kTaskDefs[] = {
    // name               group     work bound               unit           host ps/unit                   source
    {"dji_link",          kLink,    work::kDjiLink,          "bytes",       host_cost_ps::kDjiByte,          CostSource::kMeasured},
    {"can_link",          kLink,    work::kCanLink,          "CAN frames",  host_cost_ps::kCanFrame,         CostSource::kMeasured},
    {"state_estimate",    kControl, work::kStateEstimate,    "MACs",        host_cost_ps::kEstimateUnit,     CostSource::kMeasured},
    {"tracking_control",  kControl, work::kTrackingControl,  "commands",    host_cost_ps::kCommand,          CostSource::kMeasured},
    {"safety_supervisor", kControl, work::kSafetySupervisor, "checks",      host_cost_ps::kSafetyCheck,      CostSource::kMeasured},
    {"camera_frame",      kVision,  work::kCameraFrame,      "pixels",      host_cost_ps::kFramePixel,       CostSource::kMeasured},
    {"subject_track",     kVision,  work::kSubjectTrack,     "point tracks", host_cost_ps::kPointTrack,       CostSource::kMeasured},
    {"klt_motion_field",  kVision,  work::kKltMotionField,   "point tracks", host_cost_ps::kPointTrack,      CostSource::kMeasured},
    {"snippet_embed",     kVision,  work::kSnippetEmbed,     "int8 MACs",   host_cost_ps::kInt8Mac,          CostSource::kMeasured},
    {"action_network",    kVision,  work::kActionNetwork,    "int8 MACs",   host_cost_ps::kInt8Mac,          CostSource::kMeasured},
    {"camera_motion",     kVision,  work::kCameraMotion,     "MACs",        host_cost_ps::kCameraMotionMac,  CostSource::kMeasured},
    {"health",            kHealth,  work::kHealth,           "records",     host_cost_ps::kHealthRecord,     CostSource::kMeasured},
};
inline constexpr std::size_t kTaskCount = sizeof(kTaskDefs) / sizeof(kTaskDefs[0]);

// Task indices (the order of kTaskDefs; the film pipeline's App registers its tasks in this order).
// Within a group the tasks run one after the other in this order in the same job, so a task may
// use what an earlier one of its group computed in that job (in-group hand-over); between groups
// values pass only through LET slots. Hence the order: the tracking controller before the safety
// supervisor that gates its setpoint, the subject before the background tracks that exclude it.
enum TaskIndex : std::uint8_t {
  kDjiLinkTask, kCanLinkTask, kStateEstimateTask, kTrackingControlTask, kSafetySupervisorTask,
  kCameraFrameTask, kSubjectTrackTask, kKltMotionFieldTask, kSnippetEmbedTask, kActionNetworkTask,
  kCameraMotionTask, kHealthTask,
};
static_assert(kHealthTask + 1 == kTaskCount, "TaskIndex and kTaskDefs must list the same tasks");

}  // namespace imitfilm::boards
