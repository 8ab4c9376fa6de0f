#include "film/app/film_app.hpp"
#include "film/app/shot_planner.hpp"

#include <cstdio>
#include <cstring>

#include "hal/can/dronecan/messages.hpp"
#include "hal/dji/wire.hpp"
#include "models/nets/quant_blob.hpp"
#include "models/weights/shipped.hpp"
#include "rt/crc32.hpp"

namespace imitfilm::film::app {

namespace {
// The boards' shared task table (boards/common/work_bounds.hpp), which this app implements in order.
constexpr const char* kTaskNames[kFilmTaskCount] = {
    "dji_link",      "can_link",       "state_estimate", "tracking_control", "safety_supervisor", "camera_frame",
    "subject_track", "klt_motion_field", "snippet_embed", "action_network",  "camera_motion",     "health"};
}  // namespace

const char* to_string(LinkPhase p) {
  switch (p) {
    case LinkPhase::kActivating: return "activating";
    case LinkPhase::kSettingRates: return "setting broadcast rates";
    case LinkPhase::kObtainingAuthority: return "obtaining control authority";
    case LinkPhase::kFlying: return "flying";
    case LinkPhase::kReleasing: return "releasing control authority";
    case LinkPhase::kDone: return "done";
  }
  return "unknown";
}

const char* to_string(FilmAppStatus s) {
  switch (s) {
    case FilmAppStatus::kOk: return "ok";
    case FilmAppStatus::kBadConfig: return "the film configuration was refused";
    case FilmAppStatus::kModelsRefused: return "the integer networks (shipped, or --models) did not read or configure";
    case FilmAppStatus::kStyleMismatch:
      return "the style file was made with other models (model digest differs): make it again with `imitfilm style` and the models this flight flies";
    case FilmAppStatus::kFrontEndRefused: return "the perception front end refused its configuration";
    case FilmAppStatus::kScheduleMismatch: return "the board's task table does not list the film app's tasks in order";
    case FilmAppStatus::kActionOverrideRefused:
      return "the substitute action networks were refused (see action_override_status())";
  }
  return "unknown";
}

const char* to_string(ActionOverrideStatus s) {
  switch (s) {
    case ActionOverrideStatus::kOk: return "ok";
    case ActionOverrideStatus::kBadCount:
      return "the action-network override needs one network, or one per style-file segment";
    case ActionOverrideStatus::kBadBlob: return "an override blob is missing, damaged or not a quantised action network";
    case ActionOverrideStatus::kOtherModels:
      return "an override action network was made for other encoders or another style network than the models flown (digest differs)";
    case ActionOverrideStatus::kLayerRefused: return "an override action network's layers were refused by the integer runtime";
    case ActionOverrideStatus::kNotGiven:
      return "the log was flown with substitute action networks (the scratch baseline) and none are set for its replay";
    case ActionOverrideStatus::kNotTheFlown:
      return "the substitute action networks set are not the ones the log was flown with (count or CRC-32 differs)";
  }
  return "unknown";
}

FilmApp::FilmApp()
    : dji_(dji_stream_), reassembler_(hal::can::dronecan::known_signature), safety_(SafetyLimits{}) {
  FilmTask* t[kFilmTaskCount] = {&dji_link_task_,      &can_link_task_,         &state_estimate_task_,
                                 &tracking_control_task_, &safety_supervisor_task_, &camera_frame_task_,
                                 &subject_track_task_, &klt_motion_field_task_, &snippet_embed_task_,
                                 &action_network_task_, &camera_motion_task_,   &health_task_};
  for (std::size_t i = 0; i < kFilmTaskCount; ++i) {
    t[i]->attach(this);
    tasks_[i] = t[i];
  }
  planner_.step_s = 0.5;  // a waypoint is due one vision period after it becomes visible (LET)
}

CameraPose FilmApp::camera_pose(const DroneEstimate& e) const {
  return CameraPose{e.position_m, e.yaw_rad, e.gimbal_pitch_rad};
}

void FilmApp::start_segment(std::size_t segment) {
  if (segment >= style_.n_segments) return;
  vision_.segment = static_cast<std::uint8_t>(segment);
  held_line_ = {};
  held_orbit_ = {};
  live_count_ = 0;
  const StyleSegment& s = style_.segments[segment];
  if (s.has_initial_action) {
    action_ = sanitize_action(s.initial_action);
    have_action_ = true;
  } else {
    have_action_ = false;
  }
}

void FilmApp::maybe_inject(rt::TaskContext& ctx) {
  if (config_.inject_task != ctx.task_id || config_.inject_every == 0) return;
  if ((ctx.job + 1) % config_.inject_every == 0) ctx.inject_cost_us(config_.inject_cost_us);
}

void FilmApp::reset_state() {
  link_slot_ = {};
  range_slot_ = {};
  estimate_slot_ = {};
  control_slot_ = {};
  vision_slot_ = {};
  link_command_ = {};
  link_command_seen_ = 0;
  link_ = {};
  dji_.reset();
  next_request_us_ = 0;
  request_pending_ = false;
  ended_since_ns_ = -1;
  reassembler_ = hal::can::dronecan::Reassembler(hal::can::dronecan::known_signature);
  range_ = {};
  control_link_ = {};
  control_range_ = {};
  control_vision_ = {};
  control_vision_version_ = 0;
  last_vision_commit_ns_ = -1;
  vision_late_streak_ = 0;
  consecutive_vision_misses_ = 0;
  home_ = {};
  estimate_ = {};
  wanted_ = {};
  safety_.reset();
  last_reason_ = SafetyReason::kNone;
  supervising_ = false;
  supervising_since_ns_ = 0;
  control_ = {};
  vision_estimate_ = {};
  frame_ok_ = false;
  frame_sequence_ = 0;
  features_ = {};
  features_fresh_ = false;
  subject_started_this_frame_ = false;
  subject_work_ = 0;
  have_detection_ = false;
  detector_sees_none_ = false;
  orientation_.reset();
  orient_sin_ = 0.0;
  orient_cos_ = 1.0;
  subject_filter_.reset();
  fg_ring_.reset();
  bg_ring_.reset();
  new_snippet_ = false;
  live_count_ = 0;
  vision_ = {};
  action_ = {};
  have_action_ = false;
  held_line_ = {};
  held_orbit_ = {};
  last_gimbal_pitch_rad_ = 0.0;
  flight_start_ns_ = -1;
  health_link_ = {};
  health_vision_ = {};
  health_control_ = {};
  stats_ = {};
}

ActionOverrideStatus FilmApp::configure_override(const ActionNetOverride& o, std::size_t n_segments,
                                                std::uint64_t models_digest) {
  override_entry_ = 0;
  override_blob_status_ = models::blob::BlobStatus::kOk;
  if (o.count == 0 || o.count > kMaxSegments || (o.count != 1 && o.count != n_segments)) {
    return ActionOverrideStatus::kBadCount;
  }
  static models::nets::QuantModels q;  // ~150 KiB, init only (a whole models blob is read into it too)
  for (std::size_t i = 0; i < o.count; ++i) {
    override_entry_ = i;
    // An action blob names the networks it was made for in its digest field; a whole models blob
    // (its action network is the one flown) is named by its own encoders and style network.
    models::blob::BlobHeader h;
    std::uint64_t named = 0;
    if (o.blob[i] != nullptr &&
        models::nets::read_quant_blob(o.blob[i], o.size[i], q, &h) == models::blob::BlobStatus::kOk) {
      override_blob_status_ = models::blob::BlobStatus::kOk;
      named = models::nets::style_models_digest(q, h.data_digest);
    } else {
      override_blob_status_ = o.blob[i] == nullptr ? models::blob::BlobStatus::kTooSmall
                                                   : models::nets::read_quant_action_blob(o.blob[i], o.size[i], q, &h);
      if (override_blob_status_ != models::blob::BlobStatus::kOk) return ActionOverrideStatus::kBadBlob;
      named = h.data_digest;
    }
    if (named != models_digest) return ActionOverrideStatus::kOtherModels;
    if (override_nets_[i].configure(q) != models::nets::IntStatus::kOk) return ActionOverrideStatus::kLayerRefused;
  }
  override_entry_ = 0;
  return ActionOverrideStatus::kOk;
}

FilmAppStatus FilmApp::setup(const FilmConfig& config) {
  override_status_ = ActionOverrideStatus::kOk;  // this configure's, whichever step refuses it
  if (schedule_ == nullptr || schedule_->n_tasks != kFilmTaskCount) return FilmAppStatus::kScheduleMismatch;
  for (std::size_t i = 0; i < kFilmTaskCount; ++i) {
    if (std::strcmp(schedule_->tasks[i].name, kTaskNames[i]) != 0) return FilmAppStatus::kScheduleMismatch;
  }
  config_status_ = validate(config, &style_status_);
  if (config_status_ != FilmConfigStatus::kOk) return FilmAppStatus::kBadConfig;
  // The flight runs on exactly what its log's config record will hold (floats rounded to f32),
  // so a replay rebuilt from the log computes the very same bits.
  // Decoded into locals first: a refused configuration leaves the app's own untouched.
  static std::uint8_t encoded[kMaxFilmConfigBytes];
  static FilmConfig candidate;
  static StyleFile candidate_style;
  std::size_t n = 0;
  config_status_ = encode_film_config(config, encoded, sizeof encoded, n);
  if (config_status_ == FilmConfigStatus::kOk) config_status_ = decode_film_config(encoded, n, candidate);
  if (config_status_ != FilmConfigStatus::kOk) return FilmAppStatus::kBadConfig;
  decode_style_file(candidate.style_file, candidate.style_file_size, candidate_style);
  static models::nets::QuantModels q;  // ~1 MiB, init only
  models::blob::BlobHeader header;
  const ModelsOverride* other = models_override_;
  models_blob_status_ = other == nullptr ? models::weights::load_shipped(q, &header)
                        : other->blob == nullptr ? models::blob::BlobStatus::kTooSmall
                                                 : models::nets::read_quant_blob(other->blob, other->size, q, &header);
  if (models_blob_status_ != models::blob::BlobStatus::kOk) return FilmAppStatus::kModelsRefused;
  // The style file and any substitute action networks must come from these very encoders and style
  // network (NETS-031): two sets trained on the same data name the same data digest, not this one.
  const std::uint64_t networks_digest = models::nets::style_models_digest(q, header.data_digest);
  if (candidate_style.model_digest != networks_digest) return FilmAppStatus::kStyleMismatch;
  // Substitute action networks, checked before the app's configuration changes (only the override
  // networks themselves are written; a refused configure never flies).
  if (action_override_ != nullptr) {
    override_status_ = configure_override(*action_override_, candidate_style.n_segments, networks_digest);
    if (override_status_ != ActionOverrideStatus::kOk) return FilmAppStatus::kActionOverrideRefused;
  }
  // What this flight flies, by each override blob's CRC-32 (none: the shipped network; the blobs
  // passed configure_override, so each is there). The log's config record names it, and a
  // configuration that names substitute networks (a log flown with them) flies only with them.
  const std::size_t flown = action_override_ != nullptr ? action_override_->count : 0;
  std::uint32_t flown_crc[kMaxSegments] = {};
  for (std::size_t i = 0; i < flown; ++i) {
    flown_crc[i] = rt::crc32(action_override_->blob[i], action_override_->size[i]);
  }
  if (candidate.action_override_count > 0) {
    override_status_ = flown == 0 ? ActionOverrideStatus::kNotGiven
                       : flown != candidate.action_override_count ||
                               std::memcmp(flown_crc, candidate.action_override_crc, flown * sizeof flown_crc[0]) != 0
                           ? ActionOverrideStatus::kNotTheFlown
                           : ActionOverrideStatus::kOk;
    if (override_status_ != ActionOverrideStatus::kOk) return FilmAppStatus::kActionOverrideRefused;
  }
  candidate.action_override_count = flown;
  std::memcpy(candidate.action_override_crc, flown_crc, sizeof flown_crc);
  config_ = candidate;
  style_ = candidate_style;
  if (nets_.configure(q) != models::nets::IntStatus::kOk) return FilmAppStatus::kModelsRefused;
  models_overridden_ = other != nullptr;
  overridden_ = action_override_ != nullptr;
  for (std::size_t i = 0; i < kMaxSegments; ++i) {
    segment_action_[i] = !overridden_ ? &nets_.action_net()
                                      : &override_nets_[action_override_->count == 1 ? 0 : i];
  }
  if (!front_.configure(FrontEndConfig{})) return FilmAppStatus::kFrontEndRefused;
  reset_state();
  return FilmAppStatus::kOk;
}

FilmAppStatus FilmApp::configure(const FilmConfig& config, const FilmDevices& devices) {
  devices_ = devices;
  dji_stream_.set_live(devices.dji);
  camera_.set_live(devices.camera);
  can_.set_live(devices.can);
  return setup(config);
}

std::size_t FilmApp::write_config(std::uint8_t* buffer, std::size_t capacity) const {
  std::size_t n = 0;
  return encode_film_config(config_, buffer, capacity, n) == FilmConfigStatus::kOk ? n : 0;
}

bool FilmApp::configure_for_replay(const std::uint8_t* config, std::size_t size, char* error, std::size_t error_size) {
  static FilmConfig c;  // large: static, init only
  const FilmConfigStatus st = decode_film_config(config, size, c);
  if (st != FilmConfigStatus::kOk) {
    std::snprintf(error, error_size, "film configuration in the log refused: %s", to_string(st));
    return false;
  }
  devices_ = FilmDevices{};
  dji_stream_.set_live(nullptr);
  camera_.set_live(nullptr);
  can_.set_live(nullptr);
  const FilmAppStatus s = setup(c);
  if (s == FilmAppStatus::kActionOverrideRefused) {
    // Not the networks the log names, or none set: that alone is the reason. A blob refused: which way.
    const bool named = override_status_ == ActionOverrideStatus::kNotGiven ||
                       override_status_ == ActionOverrideStatus::kNotTheFlown;
    std::snprintf(error, error_size, "the film app cannot replay this log: %s%s",
                  named ? "" : "substitute action networks refused: ", to_string(override_status_));
    return false;
  }
  if (s != FilmAppStatus::kOk) {
    std::snprintf(error, error_size, "the film app cannot replay this log: %s", to_string(s));
    return false;
  }
  return true;
}

std::size_t pack_health_record(const LinkSnapshot& l, const VisionOutput& v, const ControlOutput& c, std::uint8_t* rec) {
  std::size_t k = 0;
  auto u32 = [&](std::uint64_t x) {
    hal::dji::wire::put_u32(rec + k, static_cast<std::uint32_t>(x > 0xFFFFFFFFu ? 0xFFFFFFFFu : x));
    k += 4;
  };
  rec[k++] = static_cast<std::uint8_t>(l.phase);
  rec[k++] = static_cast<std::uint8_t>(c.command.state);
  rec[k++] = l.link_up ? 1 : 0;
  rec[k++] = v.segment;
  u32(v.frames);
  u32(v.frames_failed);
  u32(v.detections);
  u32(v.snippets);
  u32(v.actions);
  u32(l.setpoints_sent);
  u32(v.live_agree);
  u32(v.live_total);
  u32(c.vision_misses_max);
  u32(l.telemetry_pushes);
  u32(l.request_timeouts);
  return k;
}

void HealthTask::latch(rt::TaskContext&) {
  // Health runs on its own thread on the board: it reads the other groups only through their
  // LET slots, never their working state.
  app_->health_link_ = app_->link_slot_.published();
  app_->health_vision_ = app_->vision_slot_.published();
  app_->health_control_ = app_->control_slot_.published();
}

void HealthTask::run(rt::TaskContext& ctx) {
  FilmApp& a = *app_;
  a.maybe_inject(ctx);
  // Once a second: what a person watching the flight wants to know, in the log and compared in replay.
  std::uint8_t rec[kHealthRecordBytes];
  const std::size_t k = pack_health_record(a.health_link_, a.health_vision_, a.health_control_, rec);
  ctx.emit(rt::RecordType::kState, channel::kStateHealth, rec, k);
  ctx.add_work(1);
}

}  // namespace imitfilm::film::app
