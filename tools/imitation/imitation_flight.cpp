#include "tools/imitation/imitation_flight.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "boards/host-sim/board.hpp"
#include "film/style/style_file.hpp"
#include "hal/can/memory_bus.hpp"
#include "hal/serial/serial_link.hpp"
#include "rt/alloc_guard.hpp"
#include "rt/log_writer.hpp"
#include "rt/virtual_executor.hpp"
#include "sim/can_peripherals/sim_rangefinder.hpp"
#include "sim/closed_loop/drone_vehicle.hpp"
#include "sim/closed_loop/flown_track.hpp"
#include "sim/closed_loop/imitation_scene.hpp"
#include "sim/closed_loop/sim_detector.hpp"
#include "sim/flight_controller/sim_fc.hpp"
#include "sim/render/renderer.hpp"
#include "tools/imitation/model_set.hpp"

namespace imitfilm::imitation {

namespace fa = film::app;

const char* to_string(FaultKind k) {
  switch (k) {
    case FaultKind::kSubjectHidden: return "subject-hidden";
    case FaultKind::kTelemetrySilent: return "telemetry-silent";
    case FaultKind::kDisconnect: return "disconnect";
    case FaultKind::kAuthorityTaken: return "authority-taken";
    case FaultKind::kRcModeP: return "rc-mode-p";
    case FaultKind::kBatteryLow: return "battery-low";
    case FaultKind::kOperatorEnd: return "operator-end";
    case FaultKind::kOperatorResume: return "operator-resume";
    case FaultKind::kCorruptBytes: return "corrupt-bytes";
    case FaultKind::kDropBytes: return "drop-bytes";
  }
  return "unknown";
}

namespace {

constexpr std::uint64_t kTickUs = 10'000;
constexpr int kVisionDivisor = 25;

// The camera as the runtime sees it: the frame the simulator rendered at the start of this tick
// (from where the aircraft and gimbal were then) is what the next grab returns. Rendering happens
// outside the runtime's jobs, so the simulator's own allocations never count as flight code's.
class FrameAheadCamera final : public hal::camera::Camera {
 public:
  void offer(const cv::Mat& luma, std::uint64_t t_us) {
    std::memcpy(frame_, luma.data, sizeof frame_);
    t_us_ = t_us;
    ++sequence_;
    fresh_ = true;
  }
  hal::camera::CameraStatus grab(std::uint8_t* luma, std::size_t capacity, hal::camera::FrameInfo& info, int) override {
    if (capacity < sizeof frame_) return hal::camera::CameraStatus::kBufferTooSmall;
    if (!fresh_) return hal::camera::CameraStatus::kTimeout;
    std::memcpy(luma, frame_, sizeof frame_);
    info.timestamp_us = t_us_;
    info.sequence = sequence_;
    info.dropped = 0;
    fresh_ = false;
    return hal::camera::CameraStatus::kOk;
  }

 private:
  std::uint8_t frame_[hal::camera::kFrameBytes] = {};
  std::uint64_t t_us_ = 0;
  std::uint32_t sequence_ = 0;
  bool fresh_ = false;
};

// The detector port: the simulated detector's answer for the frame just rendered.
class SimDetectorPort final : public fa::DetectorPort {
 public:
  void offer(const sim::Detection& d, bool hidden) {
    d_ = d;
    hidden_ = hidden;
  }
  fa::Detection detect(std::uint32_t, film::PixelBox& box) override {
    if (hidden_ || !d_.found) return fa::Detection::kNoSubject;
    box = film::PixelBox{static_cast<float>(d_.cx_px), static_cast<float>(d_.cy_px), static_cast<float>(d_.w_px),
                         static_cast<float>(d_.h_px)};
    return fa::Detection::kFound;
  }

 private:
  sim::Detection d_{};
  bool hidden_ = false;
};

class ScriptedOperator final : public fa::OperatorPort {
 public:
  void press_end() { end_ = true; }
  void press_resume() { resume_ = true; }
  void read(bool& end, bool& resume) override {
    end = end_;
    resume = resume_;
    end_ = resume_ = false;  // a press is read once
  }

 private:
  bool end_ = false, resume_ = false;
};

// The operator composes the first frame like the demo's: the subject at the demo's framing
// distance, seen from the side the demo starts on (phi = subject heading - bearing(subject ->
// camera)), at the neutral start's height, looking at the subject's mid-body.
sim::CameraPose demo_start_pose(const sim::ImitationScene& scene, const film::StyleSegment& seg) {
  sim::CameraPose p = scene.start_pose();
  const double on = std::hypot(seg.start_orient[0], seg.start_orient[1]);
  if (!(seg.framing_s > 0.0f) || !(on > 0.5)) return p;
  const sim::SubjectState st = scene.subject().at(0.0);
  const double phi = std::atan2(seg.start_orient[0], seg.start_orient[1]);
  const double bearing = st.yaw_rad - phi;
  const double h = scene.subject_height_m();
  const double d = std::clamp(scene.camera().fy_px * h / (seg.framing_s * 480.0), 5.0, 25.0);
  const double z = p.position_m.z();
  const double horizontal = std::sqrt(std::max(1.0, d * d - (z - h / 2) * (z - h / 2)));
  p.position_m = Eigen::Vector3d(st.position_m.x() + horizontal * std::cos(bearing),
                                 st.position_m.y() + horizontal * std::sin(bearing), z);
  p.yaw_rad = std::atan2(st.position_m.y() - p.position_m.y(), st.position_m.x() - p.position_m.x());
  p.pitch_rad = std::atan2(h / 2 - z, horizontal);
  return p;
}

std::string unique_pty_path() {
  static std::atomic<int> counter{0};
  return "/tmp/imitfilm-sim-fc-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

// The runtime's end of the DJI link as the app sees it: the SerialLink, plus a count of the bytes
// the runtime wrote, so that the lockstep loop can wait until all of them are readable at the FC's
// end (PtyEndpoint::wait_readable_at_master; a pty delivers asynchronously).
class CountingStream final : public hal::ByteStream {
 public:
  explicit CountingStream(hal::ByteStream& inner) : inner_(inner) {}
  hal::IoResult read(std::uint8_t* buffer, std::size_t capacity) override { return inner_.read(buffer, capacity); }
  hal::IoResult write(const std::uint8_t* data, std::size_t size) override {
    const hal::IoResult r = inner_.write(data, size);
    written_ += r.bytes;
    return r;
  }
  bool wait_readable(int timeout_ms) override { return inner_.wait_readable(timeout_ms); }
  std::uint64_t written() const { return written_; }

 private:
  hal::ByteStream& inner_;
  std::uint64_t written_ = 0;
};

// How long the loop waits for bytes written to the pty to become readable at the other end. They
// take microseconds on an idle machine; a fixed 20 ms wait for "any byte" was occasionally too
// short under load (a flight's link then started a tick later, and the flight did not repeat).
constexpr int kPtyDeliveryTimeoutMs = 2000;
// A reader that keeps up (the runtime's link task reads every 10 ms tick) has a few hundred bytes
// queued at most. More than this means nobody is reading that end (the runtime's old fd after a
// reconnect, until it reopens): the tty's 4 KiB input buffer then fills and the rest of a write can
// never become readable, so the loop does not wait for it.
constexpr std::size_t kPtyQueueWaitLimit = 2048;

}  // namespace

bool make_action_override(const std::vector<std::vector<std::uint8_t>>& blobs, fa::ActionNetOverride& o) {
  o = fa::ActionNetOverride{};
  if (blobs.size() > film::kMaxSegments) return false;
  for (std::size_t i = 0; i < blobs.size(); ++i) {
    o.blob[i] = blobs[i].data();
    o.size[i] = blobs[i].size();
  }
  o.count = blobs.size();
  return true;
}

fa::FilmApp& film_app() {
  static fa::FilmApp app;  // ~11 MiB: static storage, as on the board
  static bool scheduled = false;
  if (!scheduled) {
    app.set_schedule(boards::host_sim::kSchedule);
    scheduled = true;
  }
  return app;
}

void register_film_app() {
  static bool done = false;
  if (done) return;
  done = true;
  rt::AppRegistry::instance().add(fa::FilmApp::kName, []() -> rt::App* { return &film_app(); });
}

FlightResult fly(const FlightSetup& setup) {
  FlightResult r;
  const auto wall0 = std::chrono::steady_clock::now();
  film::StyleFile style;
  const film::StyleFileStatus sst = film::decode_style_file(setup.style_file.data(), setup.style_file.size(), style);
  if (sst != film::StyleFileStatus::kOk) {
    r.error = std::string("the style file was refused: ") + film::to_string(sst);
    return r;
  }
  for (std::size_t i = 0; i < style.n_segments; ++i) r.segments_s += style.segments[i].duration_s;
  const double max_s = setup.max_flight_s > 0 ? setup.max_flight_s : r.segments_s + 6.0;

  // The world: a new scene, the M100 where the operator put it, its flight controller on a pty.
  sim::ImitationSceneSpec spec;
  spec.seed = setup.scene_seed;
  spec.duration_s = max_s + 2.0;
  sim::ImitationScene scene(spec);
  const sim::CameraPose start = setup.match_demo_start ? demo_start_pose(scene, style.segments[0]) : scene.start_pose();
  sim::DroneVehicle vehicle(sim::DroneParams{}, sim::GimbalParams{}, start, setup.scene_seed * 7919u + 1u);
  sim::fc::SimFcConfig fc_config;
  fc_config.seed = static_cast<std::uint32_t>(setup.scene_seed);
  sim::fc::SimFlightController fc(vehicle, fc_config);
  const std::string pty = unique_pty_path();
  if (!fc.open(pty)) {
    r.error = "cannot open the simulated flight controller's pseudo-terminal: " + fc.error();
    return r;
  }
  hal::serial::SerialLinkConfig serial_config;
  serial_config.path = pty.c_str();
  hal::serial::SerialLink serial(serial_config);
  hal::can::MemoryBus bus;
  hal::can::MemoryBusNode* runtime_node = bus.attach();
  hal::can::MemoryBusNode* ranger_node = bus.attach();
  sim::can::SimRangefinder ranger(*ranger_node);
  sim::Renderer renderer(scene.scene(), scene.camera());
  sim::DetectorConfig det_config;
  det_config.seed = setup.scene_seed * 31u + 5u;
  sim::SimDetector detector(det_config);
  auto camera = std::make_unique<FrameAheadCamera>();
  SimDetectorPort detector_port;
  ScriptedOperator operator_port;

  // The runtime.
  fa::FilmApp& app = film_app();
  static fa::FilmConfig config;  // holds the style file: static, like the app
  config = fa::FilmConfig{};
  if (setup.style_file.size() > sizeof config.style_file) {
    r.error = "the style file is larger than any valid one";
    return r;
  }
  std::memcpy(config.style_file, setup.style_file.data(), setup.style_file.size());
  config.style_file_size = setup.style_file.size();
  config.intrinsics = film::Intrinsics{scene.camera().fx_px, scene.camera().fy_px, scene.camera().cx_px,
                                       scene.camera().cy_px, 640, 480};
  config.framing_gain = setup.framing_gain;
  config.inject_task = setup.inject_task;
  config.inject_every = setup.inject_every;
  config.inject_cost_us = setup.inject_cost_us;
  fa::FilmDevices devices;
  CountingStream counted_serial(serial);
  devices.dji = &counted_serial;
  devices.dji_supervisor = &serial;
  devices.can = runtime_node;
  devices.camera = camera.get();
  devices.detector = &detector_port;
  devices.operator_port = &operator_port;
  // Substitute action networks: set for this configure() only (the app copies them), so the next
  // flight on the same app object gets the shipped one again unless it asks otherwise.
  static fa::ActionNetOverride action_override;
  if (!make_action_override(setup.action_override, action_override)) {
    r.error = "more substitute action networks than a style file has segments";
    return r;
  }
  app.set_action_override(setup.action_override.empty() ? nullptr : &action_override);
  app.set_models_override(models_override());  // the models in use (model_set.hpp)
  const fa::FilmAppStatus ast = app.configure(config, devices);
  app.set_action_override(nullptr);
  app.set_models_override(nullptr);
  if (ast != fa::FilmAppStatus::kOk) {
    r.error = std::string("the film app refused to start: ") + fa::to_string(ast);
    if (ast == fa::FilmAppStatus::kBadConfig) r.error += std::string(" (") + fa::to_string(app.config_status()) + ")";
    if (ast == fa::FilmAppStatus::kModelsRefused && models_override() != nullptr) {
      r.error += " (" + models_description() + ": " + models::blob::to_string(app.models_blob_status()) + ")";
    }
    if (ast == fa::FilmAppStatus::kActionOverrideRefused) {
      r.error += std::string(" (entry ") + std::to_string(app.action_override_entry()) + ": " +
                 fa::to_string(app.action_override_status()) + ", blob: " +
                 models::blob::to_string(app.action_override_blob_status()) + ")";
    }
    return r;
  }

  // The flight log: one ring per rate group plus the executor's.
  rt::FileSink sink;
  rt::FlightLogWriter writer;
  static std::uint8_t ring_storage[5][1u << 20];
  static rt::LogRing rings[5];
  rt::FlightLogWriter* log = nullptr;
  const std::string partial = setup.log_path + ".partial";
  if (!setup.log_path.empty()) {
    if (!sink.open(partial.c_str())) {
      r.error = "cannot write the flight log '" + partial + "': " + std::strerror(sink.error_number());
      return r;
    }
    writer.open(sink, app.name());
    for (int i = 0; i < 5; ++i) {
      rings[i].init(ring_storage[i], sizeof ring_storage[i]);
      writer.add_ring(rings[i]);
    }
    log = &writer;
  }
  auto executor = std::make_unique<rt::VirtualExecutor>();  // before the seal: host-side set-up
  rt::VirtualExecutor& ex = *executor;
  if (ex.init(app, log, nullptr, boards::host_sim::kName, setup.scene_seed) != rt::ExecutorStatus::kOk) {
    r.error = "the virtual executor refused the film app's schedule";
    return r;
  }

  // Faults as timed switches.
  struct Active {
    double until_s = -1.0;
  } hidden, silent, corrupt, drop, disconnected;
  std::vector<bool> fired(setup.faults.size(), false);

  sim::FlownTrack track;
  std::vector<double> frame_times;
  cv::Mat luma;
  std::vector<sim::Box> person;
  film::SafetyState last_state = film::SafetyState::kActive;
  const std::uint64_t max_ticks = static_cast<std::uint64_t>(max_s * 100.0);
  if (setup.seal_allocations) rt::alloc_guard::seal();
  const std::uint64_t allocations0 = rt::alloc_guard::flight_code_allocations_after_seal();
  int next_progress_s = 1;
  std::uint64_t done_tick = 0;

  for (std::uint64_t tick = 0; tick < max_ticks; ++tick) {
    const std::uint64_t now_us = tick * kTickUs;
    const double t_s = static_cast<double>(now_us) * 1e-6;
    for (std::size_t i = 0; i < setup.faults.size(); ++i) {
      const FaultEvent& f = setup.faults[i];
      if (fired[i] || t_s < f.at_s) continue;
      fired[i] = true;
      switch (f.kind) {
        case FaultKind::kSubjectHidden: hidden.until_s = f.at_s + f.duration_s; break;
        case FaultKind::kTelemetrySilent: silent.until_s = f.at_s + f.duration_s; break;
        case FaultKind::kDisconnect:
          fc.disconnect();
          disconnected.until_s = f.at_s + f.duration_s;
          break;
        case FaultKind::kAuthorityTaken: fc.take_authority_away(now_us); break;
        case FaultKind::kRcModeP: fc.set_rc_mode(hal::dji::kRcModeP, now_us); break;
        case FaultKind::kBatteryLow: vehicle.set_battery_percent(15); break;
        case FaultKind::kOperatorEnd: operator_port.press_end(); break;
        case FaultKind::kOperatorResume: operator_port.press_resume(); break;
        case FaultKind::kCorruptBytes:
          corrupt.until_s = f.at_s + f.duration_s;
          fc.faults().corrupt_byte_probability = f.amount;
          break;
        case FaultKind::kDropBytes:
          drop.until_s = f.at_s + f.duration_s;
          fc.faults().drop_byte_probability = f.amount;
          break;
      }
    }
    fc.faults().silent = t_s < silent.until_s;
    if (corrupt.until_s >= 0 && t_s >= corrupt.until_s) fc.faults().corrupt_byte_probability = 0.0;
    if (drop.until_s >= 0 && t_s >= drop.until_s) fc.faults().drop_byte_probability = 0.0;
    if (disconnected.until_s >= 0 && t_s >= disconnected.until_s) {
      disconnected.until_s = -1.0;
      fc.reconnect();
    }

    // The world moves to now; the FC answers what the runtime sent and pushes telemetry.
    // Everything the FC wrote is readable at the runtime's end before the runtime's next step
    // (nothing reads the slave in between: the loop is single-threaded).
    const std::size_t unread_at_runtime = fc.pty().readable_at_slave();
    fc.step(now_us);
    const std::size_t at_runtime = unread_at_runtime + fc.bytes_written_last_step();
    if (fc.bytes_written_last_step() > 0 && at_runtime <= kPtyQueueWaitLimit &&
        !fc.pty().wait_readable_at_slave(at_runtime, kPtyDeliveryTimeoutMs)) {
      ++r.pty_delivery_timeouts;
    }
    bus.set_time_us(now_us);
    ranger.set_height_m(vehicle.drone().position_m.z());
    ranger.step(now_us);
    const sim::CameraPose pose = vehicle.camera_pose();
    track.add(t_s, pose);

    // A vision release: the camera takes the frame now, the detector looks at it.
    if (tick % kVisionDivisor == 0) {
      person.clear();
      sim::person_boxes(scene.subject().at(t_s), scene.subject_height_m(), scene.look(), person);
      renderer.render(pose, person, luma);
      camera->offer(luma, now_us);
      const sim::FrameTruth truth = sim::frame_truth_at(
          scene.scene(), scene.subject(), scene.look(), scene.camera(), [&](double) { return pose; },
          static_cast<int>(frame_times.size()), t_s, sim::Style::kFlyBy, 0);
      detector_port.offer(detector.detect(truth), t_s < hidden.until_s);
      frame_times.push_back(t_s);
      if (setup.keep_frames) r.frames.push_back(luma.clone());
    }

    const std::size_t unread_at_fc = fc.pty().readable_at_master();
    const std::uint64_t written_before = counted_serial.written();
    const auto j0 = std::chrono::steady_clock::now();
    if (ex.step() != rt::ExecutorStatus::kOk) {
      r.error = "the executor stopped (flight log write failed?)";
      break;
    }
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - j0).count();
    if (tick % kVisionDivisor == 0) {
      r.vision_tick_us.push_back(us);
    } else if (tick % 2 == 0) {
      r.control_tick_us.push_back(us);
    }
    // What the runtime wrote this tick must reach the FC before its next step.
    const std::uint64_t written = counted_serial.written() - written_before;
    if (written > 0 && unread_at_fc + written <= kPtyQueueWaitLimit &&
        !fc.pty().wait_readable_at_master(unread_at_fc + written, kPtyDeliveryTimeoutMs)) {
      ++r.pty_delivery_timeouts;
    }

    if (tick % kVisionDivisor == 0) {
      FlightSample s;
      s.t_s = t_s;
      s.camera = pose;
      s.subject_m = scene.subject().at(t_s).position_m;
      s.safety = app.safety_state();
      s.phase = app.link().phase;
      const fa::VisionOutput& v = app.vision();
      s.segment = v.segment;
      s.subject_visible = v.subject_visible;
      s.have_live_style = v.have_live_style;
      for (int k = 0; k < 5; ++k) s.live_probability[k] = v.live_probability[k];
      for (int k = 0; k < 3; ++k) {
        s.action[k] = static_cast<float>(v.action.w[k]);
        s.action[3 + k] = static_cast<float>(v.action.v[k]);
      }
      s.action[6] = static_cast<float>(v.action.s);
      s.mission_done = v.mission_done;
      r.samples.push_back(s);
      if (std::getenv("IMITFILM_DEBUG_FLIGHT") != nullptr) {
        const fa::DroneEstimate& e = app.estimate();
        const Eigen::Vector3d d = s.subject_m - pose.position_m;
        std::fprintf(stderr,
                     "t=%5.2f cam=(%6.2f,%6.2f,%5.2f) yaw=%6.1f pit=%5.1f brg=%6.1f dist=%5.1f | est=(%6.2f,%6.2f,%5.2f) "
                     "yaw=%6.1f pit=%5.1f vis=%d box=(%5.0f,%5.0f,%4.0f,%4.0f) feet=(%6.2f,%6.2f) wp=(%6.2f,%6.2f,%5.2f) "
                     "wy=%6.1f wpit=%5.1f act w=(%5.2f,%5.2f,%5.2f) v=(%5.2f,%5.2f,%5.2f) s=%4.2f st=%s ph=%d bat=%.0f rc=%d miss=%u present=%x tbat=%u\n",
                     t_s, pose.position_m.x(), pose.position_m.y(), pose.position_m.z(), pose.yaw_rad * 57.3,
                     pose.pitch_rad * 57.3, std::atan2(d.y(), d.x()) * 57.3, std::hypot(d.x(), d.y()), e.position_m.x,
                     e.position_m.y, e.position_m.z, e.yaw_rad * 57.3, e.gimbal_pitch_rad * 57.3, v.subject_visible ? 1 : 0,
                     app.last_features().box.cx, app.last_features().box.cy, app.last_features().box.w,
                     app.last_features().box.h, v.subject_feet_m.x, v.subject_feet_m.y, v.waypoint.position_m.x,
                     v.waypoint.position_m.y, v.waypoint.position_m.z, v.waypoint.yaw_rad * 57.3,
                     v.waypoint.gimbal_pitch_rad * 57.3, v.action.w[0], v.action.w[1], v.action.w[2], v.action.v[0],
                     v.action.v[1], v.action.v[2], v.action.s, film::to_string(app.safety_state()), static_cast<int>(app.link().phase), e.battery_percent, e.rc_in_f_mode ? 1 : 0, app.control().vision_misses_max,
                     app.link().telemetry.present, app.link().telemetry.battery_percent);
      }
      const std::size_t seg = v.segment < style.n_segments ? v.segment : style.n_segments - 1;
      r.frame_styles.push_back(static_cast<sim::Style>(style.segments[seg].style));
    }
    const film::SafetyState st = app.safety_state();
    if (st != last_state) {
      r.transitions.push_back(SafetyTransition{t_s, st, app.last_safety_reason()});
      last_state = st;
    }
    if (setup.progress && t_s >= next_progress_s) {
      setup.progress(t_s, max_s);
      ++next_progress_s;
    }
    // The link is done (authority released or taken away): fly one more second so every group
    // has seen it (the supervisor's state, the last records), then land the log.
    if (app.link().phase == fa::LinkPhase::kDone && done_tick == 0) done_tick = tick;
    if (done_tick != 0 && tick >= done_tick + 100) break;
  }
  r.flight_allocations = rt::alloc_guard::flight_code_allocations_after_seal() - allocations0;
  r.allocation_hooks = rt::alloc_guard::hooks_installed();
  if (setup.seal_allocations) rt::alloc_guard::unseal();
  ex.finish();
  if (log != nullptr) {
    sink.close();
    if (std::rename(partial.c_str(), setup.log_path.c_str()) != 0) {
      r.error = "cannot move the flight log into place: " + std::string(std::strerror(errno));
    }
  }
  fc.disconnect();

  const rt::RtCounters& c = ex.counters();
  r.ticks = c.ticks;
  r.deadline_misses = c.total_deadline_misses();
  r.work_bound_exceeded = c.total_work_bound_exceeded();
  r.budget_overruns = c.total_budget_overruns();
  for (std::size_t i = 0; i < fa::kFilmTaskCount; ++i) r.max_work[i] = c.max_work[i];
  r.digest = log != nullptr ? writer.digest().value() : 0;
  r.stats = app.stats();
  r.final_state = app.safety_state();
  r.final_phase = app.link().phase;
  r.flight_s = static_cast<double>(c.ticks) * 0.01;
  r.fc_setpoints = fc.stats().setpoints_applied;
  if (!track.empty()) r.truths = sim::flight_truths(scene, track, frame_times, r.frame_styles);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.ok = r.error.empty();
  return r;
}

}  // namespace imitfilm::imitation
