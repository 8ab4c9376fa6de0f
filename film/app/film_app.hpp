#pragma once
// FilmApp: the filming pipeline as one rt::App (film/app/README.md). Twelve tasks on the four rate
// groups of DESIGN.md section 3, in the order of the boards' shared task table
// (boards/common/work_bounds.hpp), every device behind a flight-log backend, so the same object
// flies the simulator (host-sim), the aircraft (tx2-m100) and replays a log bit for bit.
//
// Everything lives inside the object (about 11 MiB: the perception front end's pyramids, the
// integer networks, one camera frame): give it static storage. configure() does all the work that
// may fail; after it nothing allocates and every loop is bounded by a compile-time capacity.

#include <cstddef>
#include <cstdint>

#include "film/app/film_config.hpp"
#include "film/app/film_data.hpp"
#include "film/app/shot_planner.hpp"
#include "film/features/features.hpp"
#include "film/motion/subject_filter.hpp"
#include "film/motion/tracking_controller.hpp"
#include "film/perception/front_end.hpp"
#include "film/safety/safety_supervisor.hpp"
#include "film/style/style_file.hpp"
#include "hal/camera/camera.hpp"
#include "hal/can/can_bus.hpp"
#include "hal/can/dronecan/transfer.hpp"
#include "hal/dji/link.hpp"
#include "hal/io/byte_stream.hpp"
#include "hal/replay/recorded_camera.hpp"
#include "hal/replay/recorded_can_bus.hpp"
#include "hal/replay/recorded_stream.hpp"
#include "hal/serial/serial_link.hpp"
#include "models/blob/blob.hpp"
#include "models/nets/int_networks.hpp"
#include "rt/app.hpp"
#include "rt/let_slot.hpp"

namespace imitfilm::film::app {

// Log channels of the app's inputs and outputs (the u16 that starts each record).
namespace channel {
inline constexpr std::uint16_t kDji = 1;       // serial_rx / serial_tx of the OSDK link
inline constexpr std::uint16_t kCamera = 2;
inline constexpr std::uint16_t kCan = 3;
inline constexpr std::uint16_t kDetector = 4;  // input_bytes: u8 found, f32 cx, cy, w, h
inline constexpr std::uint16_t kOperator = 5;  // input_bytes: u8 end, u8 resume
inline constexpr std::uint16_t kSetpoint = 1;  // setpoint / gimbal_command outputs
inline constexpr std::uint16_t kStateVision = 10;
inline constexpr std::uint16_t kStateSafety = 11;
inline constexpr std::uint16_t kStateHealth = 12;
inline constexpr std::uint16_t kStateEstimate = 13;
}  // namespace channel

// The external detector's port (DESIGN.md section 4): a box for the frame just taken, where a
// detector exists (the simulator's, a CUDA detector on the board). Called once per vision job. A
// detector that looked and saw no subject (occluded, out of the picture) says so: the frame then
// counts as "subject not visible", whatever the median-flow tracker still follows.
enum class Detection : std::uint8_t { kNoResult = 0, kFound = 1, kNoSubject = 2 };
class DetectorPort {
 public:
  virtual ~DetectorPort() = default;
  virtual Detection detect(std::uint32_t frame_sequence, PixelBox& box) = 0;
};

// The operator's two buttons: end the shot, resume after a hold.
class OperatorPort {
 public:
  virtual ~OperatorPort() = default;
  virtual void read(bool& end, bool& resume) = 0;
};

// The live devices. Any may be null: that input then reads as "nothing arrived" (and is logged so).
struct FilmDevices {
  hal::ByteStream* dji = nullptr;
  hal::serial::SerialLink* dji_supervisor = nullptr;  // poll()ed every link tick when set (reopen)
  hal::can::CanBus* can = nullptr;
  hal::camera::Camera* camera = nullptr;
  DetectorPort* detector = nullptr;
  OperatorPort* operator_port = nullptr;
};

enum class FilmAppStatus : std::uint8_t {
  kOk,
  kBadConfig,       // validate() refused the configuration (config_status() says why)
  kModelsRefused,   // the integer networks (shipped, or a ModelsOverride) did not read or configure
  kStyleMismatch,   // the style file was made with other models (digest differs)
  kFrontEndRefused,
  kScheduleMismatch,  // the board's table does not list the app's twelve tasks in order
  kActionOverrideRefused,  // the substitute action networks were refused (action_override_status() says why)
};
const char* to_string(FilmAppStatus s);

// A substitute for the shipped action network (FAPP-034): the host's closed-loop evaluation flies
// the scratch baseline (Huang et al. 2019: an action network trained from scratch on the demo alone,
// models/trainer/scratch.hpp) with the shipped encoders and style network. Each entry is a quantised
// action blob (models/nets/quant_blob.hpp, read_quant_action_blob): `count` == 1 serves every segment
// of the style file, `count` == the style file's segment count gives segment i its own network
// (a mixed demo's baseline learns each segment from that segment alone). Every blob must name the
// encoders and style network flown in its digest field (models/nets style_models_digest, as the
// style file's model digest does: an action network is trained on their embeddings and style
// feature, so one made for a sibling set trained on the same data is refused; a whole models blob
// is named by its own encoders and style network) and its layers must pass kernels/qnn;
// configure() copies what it needs, the bytes need to live only until then.
// The networks themselves are not in the flight log (an action network is ~41 KB, the config
// record at most 4 KiB), but their blobs' CRC-32s are (FilmConfig::action_override_crc): a log
// flown with an override replays only with the same blobs set, and says so without them.
struct ActionNetOverride {
  const std::uint8_t* blob[kMaxSegments] = {};
  std::size_t size[kMaxSegments] = {};
  std::size_t count = 0;
};
enum class ActionOverrideStatus : std::uint8_t {
  kOk,
  kBadCount,      // count is 0, above kMaxSegments, or neither 1 nor the style file's segment count
  kBadBlob,       // a blob is missing, damaged or not an action network (action_override_blob_status())
  kOtherModels,   // a blob was made for other encoders / style network (its digest is not theirs)
  kLayerRefused,  // a blob's layers were refused by the integer runtime (IntActionNet::configure)
  kNotGiven,      // the configuration (a log's) names substitute networks and none are set (FAPP-052)
  kNotTheFlown,   // the networks set are not the ones the configuration names (count or CRC-32 differs)
};
const char* to_string(ActionOverrideStatus s);

// Other models for the whole flight (FAPP-051): a quantised blob as `imitfilm train` writes it
// (quant.imfb: encoders, style network, action network), flown in place of the shipped one, so a
// trained variant can be flown and judged in closed loop without building it into the binary
// (the host tools' --models DIR). The flight binary flies the shipped models only. configure()
// reads and checks the blob (CRC, version, shapes, kernels/qnn's checks on each layer); the style
// file must name its networks (model digest = models/nets style_models_digest) and substitute action networks
// (ActionNetOverride) must be made for it. The bytes need to live only until configure() returns.
// Not in the flight log (a blob is ~150 KB, the config record at most 4 KiB): a log flown with
// other models replays only with them.
struct ModelsOverride {
  const std::uint8_t* blob = nullptr;
  std::size_t size = 0;
};

// Counters for people (health records, the report); never used to decide anything.
struct FilmStats {
  std::uint64_t frames = 0, frames_failed = 0, detections = 0;
  std::uint64_t snippets = 0, actions = 0, waypoints = 0;
  std::uint64_t setpoints_sent = 0, gimbal_sent = 0;
  std::uint64_t live_agree = 0, live_total = 0;  // live self-check: snippets classified as the segment's style
  std::uint32_t vision_misses_max = 0;
};

// The state estimate's step from the link's snapshot (StateEstimateTask; boards/tools/probe times
// the same function). The first position fix sets the home point.
struct EstimateHome {
  bool set = false;
  double lat_rad = 0.0, lon_rad = 0.0;
};
void update_estimate(const LinkSnapshot& l, const RangeSnapshot& r, EstimateHome& home, DroneEstimate& e);

class FilmApp;

// One task with a back pointer to its app; the app owns all state.
class FilmTask : public rt::Task {
 public:
  void attach(FilmApp* app) { app_ = app; }

 protected:
  FilmApp* app_ = nullptr;
};

class DjiLinkTask final : public FilmTask {
 public:
  void latch(rt::TaskContext& ctx) override;
  void run(rt::TaskContext& ctx) override;
  void commit(rt::TaskContext& ctx) override;
};
class CanLinkTask final : public FilmTask {
 public:
  void run(rt::TaskContext& ctx) override;
  void commit(rt::TaskContext& ctx) override;
};
class StateEstimateTask final : public FilmTask {
 public:
  void latch(rt::TaskContext& ctx) override;
  void run(rt::TaskContext& ctx) override;
  void commit(rt::TaskContext& ctx) override;
};
class TrackingControlTask final : public FilmTask {
 public:
  void latch(rt::TaskContext& ctx) override;
  void run(rt::TaskContext& ctx) override;
};
class SafetySupervisorTask final : public FilmTask {
 public:
  void run(rt::TaskContext& ctx) override;
  void commit(rt::TaskContext& ctx) override;
};
class CameraFrameTask final : public FilmTask {
 public:
  void latch(rt::TaskContext& ctx) override;
  void run(rt::TaskContext& ctx) override;
};
class SubjectTrackTask final : public FilmTask {
 public:
  void run(rt::TaskContext& ctx) override;
};
class KltMotionFieldTask final : public FilmTask {
 public:
  void run(rt::TaskContext& ctx) override;
};
class SnippetEmbedTask final : public FilmTask {
 public:
  void run(rt::TaskContext& ctx) override;
};
class ActionNetworkTask final : public FilmTask {
 public:
  void run(rt::TaskContext& ctx) override;
};
class CameraMotionTask final : public FilmTask {
 public:
  void run(rt::TaskContext& ctx) override;
  void commit(rt::TaskContext& ctx) override;
};
class HealthTask final : public FilmTask {
 public:
  void latch(rt::TaskContext& ctx) override;
  void run(rt::TaskContext& ctx) override;
};

inline constexpr std::size_t kFilmTaskCount = 12;
inline constexpr std::size_t kLiveStyleWindow = 16;  // snippets the live self-check classifies

class FilmApp final : public rt::App {
 public:
  static constexpr const char* kName = "film";
  FilmApp();

  // The board's schedule (the twelve tasks of boards/common/work_bounds.hpp, in order).
  void set_schedule(const rt::ScheduleTable& table) { schedule_ = &table; }
  // Live flight: checks the configuration, loads the shipped networks (or a ModelsOverride's),
  // checks the style file's model digest. Nothing after this may fail.
  FilmAppStatus configure(const FilmConfig& config, const FilmDevices& devices);
  FilmConfigStatus config_status() const { return config_status_; }
  StyleFileStatus style_status() const { return style_status_; }

  // Fly with substitute action networks (ActionNetOverride; nullptr: the shipped one). Like the
  // schedule, an app-level setting: every later configure() and configure_for_replay() applies it
  // until it is set back to nullptr. The pointer must stay valid while it is set.
  void set_action_override(const ActionNetOverride* o) { action_override_ = o; }
  ActionOverrideStatus action_override_status() const { return override_status_; }
  std::size_t action_override_entry() const { return override_entry_; }  // the entry refused
  models::blob::BlobStatus action_override_blob_status() const { return override_blob_status_; }
  // True when the configured flight uses substitute action networks.
  bool action_overridden() const { return overridden_; }
  // Fly other models (ModelsOverride; nullptr: the shipped ones), an app-level setting like the
  // action override: applied by every later configure() and configure_for_replay() until set back.
  // A blob that does not read or configure is kModelsRefused; models_blob_status() says why.
  void set_models_override(const ModelsOverride* m) { models_override_ = m; }
  models::blob::BlobStatus models_blob_status() const { return models_blob_status_; }
  // True when the configured flight flies other models than the shipped ones.
  bool models_overridden() const { return models_overridden_; }

  const char* name() const override { return kName; }
  const rt::ScheduleTable& schedule() const override { return *schedule_; }
  rt::Task* const* tasks() override { return tasks_; }
  std::size_t write_config(std::uint8_t* buffer, std::size_t capacity) const override;
  bool configure_for_replay(const std::uint8_t* config, std::size_t size, char* error, std::size_t error_size) override;

  // Read-only views for tools (the report, the simulator's telemetry display).
  const LinkSnapshot& link() const { return link_slot_.published(); }
  const DroneEstimate& estimate() const { return estimate_slot_.published(); }
  const VisionOutput& vision() const { return vision_slot_.published(); }
  const ControlOutput& control() const { return control_slot_.published(); }
  const FilmStats& stats() const { return stats_; }
  const StyleFile& style() const { return style_; }
  SafetyState safety_state() const { return safety_.state(); }
  SafetyReason last_safety_reason() const { return last_reason_; }
  const FrameFeatures& last_features() const { return features_; }
  const std::uint8_t* last_frame() const { return frame_; }

 private:
  friend class DjiLinkTask;
  friend class CanLinkTask;
  friend class StateEstimateTask;
  friend class TrackingControlTask;
  friend class SafetySupervisorTask;
  friend class CameraFrameTask;
  friend class SubjectTrackTask;
  friend class KltMotionFieldTask;
  friend class SnippetEmbedTask;
  friend class ActionNetworkTask;
  friend class CameraMotionTask;
  friend class HealthTask;

  FilmAppStatus setup(const FilmConfig& config);
  // Reads, checks and configures the override's networks into override_nets_ (init only).
  ActionOverrideStatus configure_override(const ActionNetOverride& o, std::size_t n_segments,
                                          std::uint64_t models_digest);
  void reset_state();
  // Test hook (FilmConfig::inject_*): extra virtual run time for the configured task's jobs.
  void maybe_inject(rt::TaskContext& ctx);
  CameraPose camera_pose(const DroneEstimate& e) const;
  // A new segment of the style file: its initial action (where the style file knows it), a fresh
  // live self-check.
  void start_segment(std::size_t segment);

  const rt::ScheduleTable* schedule_ = nullptr;
  FilmConfig config_{};
  FilmConfigStatus config_status_ = FilmConfigStatus::kOk;
  StyleFileStatus style_status_ = StyleFileStatus::kOk;
  StyleFile style_{};
  FilmDevices devices_{};

  // Flight-log backends of every device (live: forward and record; replay: return the log).
  hal::RecordedStream dji_stream_{nullptr, channel::kDji};
  hal::RecordedCamera camera_{nullptr, channel::kCamera};
  hal::RecordedCanBus can_{nullptr, channel::kCan};

  // LET slots between groups.
  rt::LetSlot<LinkSnapshot> link_slot_;
  rt::LetSlot<RangeSnapshot> range_slot_;
  rt::LetSlot<DroneEstimate> estimate_slot_;
  rt::LetSlot<ControlOutput> control_slot_;
  rt::LetSlot<VisionOutput> vision_slot_;

  // link group
  hal::dji::DjiLink dji_;
  ControlOutput link_command_{};       // latched
  std::uint64_t link_command_seen_ = 0;
  LinkSnapshot link_{};
  std::uint64_t next_request_us_ = 0;
  bool request_pending_ = false;
  rt::TimeNs ended_since_ns_ = -1;   // when the supervisor first reported the shot ended
  hal::can::dronecan::Reassembler reassembler_;
  RangeSnapshot range_{};
  // control group
  LinkSnapshot control_link_{};
  RangeSnapshot control_range_{};
  VisionOutput control_vision_{};
  std::uint64_t control_vision_version_ = 0;
  rt::TimeNs last_vision_commit_ns_ = -1;
  std::uint32_t vision_late_streak_ = 0;   // vision jobs in a row committed after their deadline
  std::uint32_t consecutive_vision_misses_ = 0;
  EstimateHome home_{};
  DroneEstimate estimate_{};
  Setpoint wanted_{};
  TrackingConfig tracking_{};
  SafetySupervisor safety_;
  SafetyReason last_reason_ = SafetyReason::kNone;
  bool supervising_ = false;
  rt::TimeNs supervising_since_ns_ = 0;
  ControlOutput control_{};
  // vision group
  DroneEstimate vision_estimate_{};
  std::uint8_t frame_[hal::camera::kFrameBytes] = {};
  bool frame_ok_ = false;
  bool front_started_ = false;
  std::uint32_t frame_sequence_ = 0;
  FrontEnd front_;
  FrameFeatures features_{};
  bool features_fresh_ = false;          // this job produced a feature frame
  bool subject_started_this_frame_ = false;
  std::uint32_t subject_work_ = 0;
  PixelBox detection_{};
  bool have_detection_ = false;
  bool detector_sees_none_ = false;
  OrientationEstimator orientation_;
  double orient_sin_ = 0.0, orient_cos_ = 1.0;  // for the next frame's foreground feature
  SubjectKalman subject_filter_;
  PlannerConfig planner_{};
  SnippetRing<kFgDim> fg_ring_;
  SnippetRing<kBgDim> bg_ring_;
  models::nets::IntNetworks nets_;
  // The action network of each style-file segment: the shipped one inside nets_, or an override's.
  models::nets::IntActionNet override_nets_[kMaxSegments];
  models::nets::IntActionNet* segment_action_[kMaxSegments] = {};
  const ActionNetOverride* action_override_ = nullptr;
  ActionOverrideStatus override_status_ = ActionOverrideStatus::kOk;
  std::size_t override_entry_ = 0;
  models::blob::BlobStatus override_blob_status_ = models::blob::BlobStatus::kOk;
  bool overridden_ = false;
  const ModelsOverride* models_override_ = nullptr;
  models::blob::BlobStatus models_blob_status_ = models::blob::BlobStatus::kOk;
  bool models_overridden_ = false;
  float fg_window_[kSnippetLen * kFgDim] = {};
  float bg_window_[kSnippetLen * kBgDim] = {};
  std::int8_t fg_emb_[32] = {};
  std::int8_t bg_emb_[64] = {};
  bool new_snippet_ = false;
  std::int8_t live_fg_[kLiveStyleWindow * 32] = {};
  std::int8_t live_bg_[kLiveStyleWindow * 64] = {};
  std::uint32_t live_count_ = 0;      // snippets in the live window of the current segment
  float live_logits_[kNumStyles] = {};
  VisionOutput vision_{};
  Action action_{};
  bool have_action_ = false;
  HeldLine held_line_{};  // the segment's fly-by line (PlanRules::hold_line), unset at each segment start
  HeldOrbit held_orbit_{};  // the segment's orbit (PlanRules::hold_orbit), unset at each segment start
  double last_gimbal_pitch_rad_ = 0.0;
  rt::TimeNs flight_start_ns_ = -1;   // the first frame with the subject: the shot's clock starts
  // health group
  LinkSnapshot health_link_{};
  VisionOutput health_vision_{};
  ControlOutput health_control_{};
  FilmStats stats_{};

  DjiLinkTask dji_link_task_;
  CanLinkTask can_link_task_;
  StateEstimateTask state_estimate_task_;
  TrackingControlTask tracking_control_task_;
  SafetySupervisorTask safety_supervisor_task_;
  CameraFrameTask camera_frame_task_;
  SubjectTrackTask subject_track_task_;
  KltMotionFieldTask klt_motion_field_task_;
  SnippetEmbedTask snippet_embed_task_;
  ActionNetworkTask action_network_task_;
  CameraMotionTask camera_motion_task_;
  HealthTask health_task_;
  rt::Task* tasks_[kFilmTaskCount];
};

// The DJI <-> pipeline frame conversions at the link boundary (film/app/README.md, "Frames").
// DJI ground frame: x North, y East, z up (velocity), yaw clockwise from North in degrees.
double enu_yaw_from_dji_quaternion(float q0, float q1, float q2, float q3);
hal::dji::Setpoint to_dji_setpoint(const Setpoint& s);
hal::dji::GimbalSpeed to_dji_gimbal_speed(double pitch_rate_rad_s);


// The health record (HealthTask, log channel kStateHealth): link phase, safety state, link up,
// segment, then eleven u32 counters. Writes kHealthRecordBytes into `out`; returns that size.
inline constexpr std::size_t kHealthRecordBytes = 48;
std::size_t pack_health_record(const LinkSnapshot& l, const VisionOutput& v, const ControlOutput& c, std::uint8_t* out);

}  // namespace imitfilm::film::app
