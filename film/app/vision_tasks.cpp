// The vision group (4 Hz): frame, subject, background motion, snippet embeddings with the live
// style self-check, the action network, camera-motion estimation (DESIGN.md sections 4, 5 and 7).
#include <cstring>

#include "film/app/film_app.hpp"
#include "film/app/shot_planner.hpp"
#include "hal/dji/wire.hpp"

namespace imitfilm::film::app {

namespace {
constexpr float kFrameDtS = 0.25f;  // the vision period: the models' frame interval
constexpr std::uint32_t kPyramidPixels = 640 * 480 + 320 * 240 + 160 * 120 + 80 * 60;
constexpr std::uint32_t kFramePixels = 640 * 480;
constexpr std::uint32_t lstm_macs(std::uint32_t in, std::uint32_t h) { return 4 * h * (in + h); }
constexpr std::uint32_t kEncoderMacs = 8 * (lstm_macs(128, 64) + lstm_macs(6, 32));
constexpr std::uint32_t kStyleStepMacs = lstm_macs(32, 32) + lstm_macs(64, 64) + 2 * (32 + 64);
constexpr std::uint32_t kActionMacs = 192 * 128 + 128 * 64 + 71 * 64 + 64 * 7;
constexpr std::uint32_t kCameraMotionMacs = 2 * 864;

// Softmax of 5 logits, deterministic (rt::det::exp).
void softmax5(const float* logits, float* p) {
  float m = logits[0];
  for (int i = 1; i < kNumStyles; ++i) m = logits[i] > m ? logits[i] : m;
  double e[kNumStyles], sum = 0.0;
  for (int i = 0; i < kNumStyles; ++i) {
    e[i] = rt::det::exp(static_cast<double>(logits[i] - m));
    sum += e[i];
  }
  for (int i = 0; i < kNumStyles; ++i) p[i] = static_cast<float>(e[i] / sum);
}
int argmax5(const float* p) {
  int best = 0;
  for (int i = 1; i < kNumStyles; ++i) best = p[i] > p[best] ? i : best;
  return best;
}
}  // namespace

void CameraFrameTask::latch(rt::TaskContext&) { app_->vision_estimate_ = app_->estimate_slot_.published(); }

void CameraFrameTask::run(rt::TaskContext& ctx) {
  FilmApp& a = *app_;
  a.maybe_inject(ctx);
  a.camera_.bind(&ctx);
  a.features_fresh_ = false;
  hal::camera::FrameInfo info;
  const hal::camera::CameraStatus st = a.camera_.grab(a.frame_, sizeof a.frame_, info, 50);
  a.frame_ok_ = st == hal::camera::CameraStatus::kOk;
  a.frame_sequence_ = info.sequence;
  std::uint32_t work = 0;
  if (!a.frame_ok_) {
    ++a.stats_.frames_failed;
    ++a.vision_.frames_failed;
  } else {
    ++a.stats_.frames;
    work = kFramePixels;
    if (a.front_.started()) {
      const klt::ImageView view{a.frame_, 640, 480, 640};
      if (a.front_.begin_frame(view) == FrontEndStatus::kOk) work += kPyramidPixels;
    }
  }
  ctx.add_work(work);
}

void SubjectTrackTask::run(rt::TaskContext& ctx) {
  FilmApp& a = *app_;
  a.maybe_inject(ctx);
  a.have_detection_ = false;
  a.detector_sees_none_ = false;
  a.subject_started_this_frame_ = false;
  if (!a.frame_ok_) return;
  // The external detector's answer for this frame, logged: u8 Detection, f32 cx, cy, w, h.
  std::uint8_t rec[17] = {};
  const rt::LoggedInput det{rt::RecordType::kInputBytes, channel::kDetector};
  const long n = det.read(ctx, rec, sizeof rec, [&](std::uint8_t* b, std::size_t) -> std::size_t {
    PixelBox box;
    const Detection d = a.devices_.detector != nullptr ? a.devices_.detector->detect(a.frame_sequence_, box)
                                                       : Detection::kNoResult;
    const bool found = d == Detection::kFound;
    b[0] = static_cast<std::uint8_t>(d);
    hal::dji::wire::put_f32(b + 1, found ? box.cx : 0.0f);
    hal::dji::wire::put_f32(b + 5, found ? box.cy : 0.0f);
    hal::dji::wire::put_f32(b + 9, found ? box.w : 0.0f);
    hal::dji::wire::put_f32(b + 13, found ? box.h : 0.0f);
    return 17;
  });
  if (n == 17 && rec[0] == 1) {
    const PixelBox d{hal::dji::wire::get_f32(rec + 1), hal::dji::wire::get_f32(rec + 5),
                     hal::dji::wire::get_f32(rec + 9), hal::dji::wire::get_f32(rec + 13)};
    // A detector box is an input from outside: used only when it is a box inside the image.
    if (finite(d.cx) && finite(d.cy) && finite(d.w) && finite(d.h) && d.w >= 4.0f && d.h >= 4.0f && d.w <= 640.0f &&
        d.h <= 480.0f && d.cx >= 0.0f && d.cy >= 0.0f && d.cx <= 640.0f && d.cy <= 480.0f) {
      a.detection_ = d;
      a.have_detection_ = true;
      ++a.stats_.detections;
      ++a.vision_.detections;
    }
  } else if (n == 17 && rec[0] == static_cast<std::uint8_t>(Detection::kNoSubject)) {
    a.detector_sees_none_ = true;
  }
  const klt::ImageView view{a.frame_, 640, 480, 640};
  if (!a.front_.started()) {
    // The shot starts with the operator's box (or the first detection) on this frame.
    const PixelBox* first = a.config_.has_first_box ? &a.config_.first_box : (a.have_detection_ ? &a.detection_ : nullptr);
    if (first != nullptr && a.front_.start(view, *first) == FrontEndStatus::kOk) {
      a.subject_started_this_frame_ = true;
      a.features_.box = *first;
      a.features_.subject_visible = true;
      ctx.add_work(0);
    }
    return;
  }
  std::uint32_t work = 0;
  a.front_.track_subject(a.have_detection_ ? &a.detection_ : nullptr, work);
  a.subject_work_ = work;
  ctx.add_work(work);
}

void KltMotionFieldTask::run(rt::TaskContext& ctx) {
  FilmApp& a = *app_;
  a.maybe_inject(ctx);
  if (!a.frame_ok_ || !a.front_.started() || a.subject_started_this_frame_) return;
  if (a.front_.track_background(kFrameDtS, a.orient_sin_, a.orient_cos_, a.features_) != FrontEndStatus::kOk) return;
  a.features_fresh_ = true;
  if (a.detector_sees_none_) {
    // The detector saw no subject: the frame's foreground is "not visible", as in the training data.
    a.features_.subject_visible = false;
    a.features_.fg = make_fg_feature(0, 0, 0, 0, 640, 480, a.orient_sin_, a.orient_cos_);
  }
  // features_.work counts the subject's point tracks too; subject_track added those already.
  ctx.add_work(a.features_.work - a.subject_work_);
}

void SnippetEmbedTask::run(rt::TaskContext& ctx) {
  FilmApp& a = *app_;
  a.maybe_inject(ctx);
  a.new_snippet_ = false;
  if (!a.features_fresh_) return;
  a.fg_ring_.push(a.features_.fg);
  a.bg_ring_.push(a.features_.bg);
  if (!a.fg_ring_.ready()) return;
  static_assert(kFgDim == 6 && kBgDim == 128, "the encoders' input sizes");
  a.fg_ring_.copy_window(a.fg_window_);
  a.bg_ring_.copy_window(a.bg_window_);
  if (a.nets_.encode_fg(a.fg_window_, a.fg_emb_) != models::nets::IntStatus::kOk ||
      a.nets_.encode_bg(a.bg_window_, a.bg_emb_) != models::nets::IntStatus::kOk) {
    return;
  }
  std::uint32_t work = kEncoderMacs;
  a.new_snippet_ = true;
  ++a.stats_.snippets;
  ++a.vision_.snippets;
  // The live self-check: the style network on the flight's own last kLiveStyleWindow snippets of
  // this segment. The window slides: drop the oldest row when full (bounded copies).
  if (a.live_count_ == kLiveStyleWindow) {
    std::memmove(a.live_fg_, a.live_fg_ + 32, (kLiveStyleWindow - 1) * 32);
    std::memmove(a.live_bg_, a.live_bg_ + 64, (kLiveStyleWindow - 1) * 64);
    --a.live_count_;
  }
  std::memcpy(a.live_fg_ + a.live_count_ * 32, a.fg_emb_, 32);
  std::memcpy(a.live_bg_ + a.live_count_ * 64, a.bg_emb_, 64);
  ++a.live_count_;
  std::int8_t v[96];
  if (a.nets_.style(a.live_fg_, a.live_bg_, a.live_count_, v, a.live_logits_) == models::nets::IntStatus::kOk) {
    softmax5(a.live_logits_, a.vision_.live_probability);
    a.vision_.have_live_style = true;
    ++a.stats_.live_total;
    ++a.vision_.live_total;
    const int want = a.style_.segments[a.vision_.segment].style;
    if (argmax5(a.vision_.live_probability) == want) {
      ++a.stats_.live_agree;
      ++a.vision_.live_agree;
    }
    work += a.live_count_ * kStyleStepMacs + 96 * 5;
  }
  ctx.add_work(work);
}

void ActionNetworkTask::run(rt::TaskContext& ctx) {
  FilmApp& a = *app_;
  a.maybe_inject(ctx);
  if (!a.new_snippet_) return;
  // The current action a_t. The network was trained on the camera's own motion at the snippet's
  // end; in flight the camera's motion is what we commanded, so w and v are the action being
  // executed (the network's previous output, or the segment's initial action), while s is
  // observed: the tracked box height. (Measured w and v of a hovering start are zero, and from zero
  // the network cannot tell a left orbit from a right one: film/app/README.md, "The current action".)
  float current[7] = {};
  if (a.have_action_) {
    for (int i = 0; i < 3; ++i) current[i] = static_cast<float>(a.action_.w[i]);
    for (int i = 0; i < 3; ++i) current[3 + i] = static_cast<float>(a.action_.v[i]);
  }
  current[6] = a.features_.subject_visible ? a.features_.box.h / 480.0f : static_cast<float>(a.action_.s);
  for (float& x : current) x = finite(x) ? x : 0.0f;
  float next[7];
  // The segment's action network: the shipped one, or the override's (FAPP-034).
  const std::size_t seg_index = a.vision_.segment < kMaxSegments ? a.vision_.segment : 0;
  models::nets::IntActionNet* net = a.segment_action_[seg_index];
  if (net == nullptr ||
      net->action(a.style_.segments[seg_index].v, a.fg_emb_, a.bg_emb_, current, next) != models::nets::IntStatus::kOk) {
    return;
  }
  // A network output is an input like any other: sanitised before use (the planner clamps again,
  // and the supervisor limits whatever comes of it).
  Action act = sanitize_action(next);
  // The demo's framing bounds the distance the network may ask for (shot_planner.hpp,
  // within_demo_framing).
  const StyleSegment& seg = a.style_.segments[a.vision_.segment];
  const PlanRules rules = seg.style < kNumStyles ? plan_rules_for(static_cast<Style>(seg.style)) : PlanRules{};
  act.s = within_demo_framing(seg, rules, act.s);
  a.action_ = act;
  a.have_action_ = true;
  ++a.stats_.actions;
  ++a.vision_.actions;
  ctx.add_work(kActionMacs);
}

void CameraMotionTask::run(rt::TaskContext& ctx) {
  FilmApp& a = *app_;
  a.maybe_inject(ctx);
  VisionOutput& o = a.vision_;
  const DroneEstimate& e = a.vision_estimate_;
  o.frames = a.stats_.frames;
  o.frame_ns = ctx.release_ns;
  const bool visible = a.front_.started() && a.features_.subject_visible &&
                       (a.features_fresh_ || a.subject_started_this_frame_) && a.frame_ok_ && !a.detector_sees_none_;
  o.subject_visible = visible;
  if (visible) o.subject_last_seen_ns = ctx.release_ns;
  if (visible && a.flight_start_ns_ < 0) {
    a.flight_start_ns_ = ctx.release_ns;
    a.start_segment(0);
  }
  a.last_gimbal_pitch_rad_ = e.gimbal_pitch_rad;

  // The style file's segments, each imitated for its demo duration, from the first frame on.
  double segment_elapsed_s = 0.0;
  if (a.flight_start_ns_ >= 0 && !o.mission_done) {
    const double elapsed_s = static_cast<double>(ctx.release_ns - a.flight_start_ns_) * 1e-9;
    double end_s = 0.0;
    std::size_t seg = 0;
    for (; seg < a.style_.n_segments; ++seg) {
      segment_elapsed_s = elapsed_s - end_s;
      end_s += a.style_.segments[seg].duration_s;
      if (elapsed_s < end_s) break;
    }
    if (seg >= a.style_.n_segments) {
      o.mission_done = true;
    } else if (seg != o.segment) {
      a.start_segment(seg);
    }
  }

  // Subject localisation and prediction.
  const CameraPose pose = a.camera_pose(e);
  bool have_meas = false;
  Vec3 feet{};
  if (visible && e.valid) {
    const PixelBox& b = a.features_.box;
    const SubjectBox sb{b.cx, b.cy, b.w, b.h};
    have_meas = localise_subject(a.config_.intrinsics, pose, sb, a.config_.subject_height_m, feet);
  }
  a.subject_filter_.update(kFrameDtS, have_meas, feet);
  o.have_subject = a.subject_filter_.initialised();
  std::uint32_t work = 0;
  if (o.have_subject) {
    work += kCameraMotionMacs;
    o.subject_feet_m = a.subject_filter_.position();
    o.subject_velocity_m_s = a.subject_filter_.velocity();
    double os = a.orient_sin_, oc = a.orient_cos_;
    a.orientation_.update(o.subject_velocity_m_s, o.subject_feet_m, pose.position_m, os, oc);
    a.orient_sin_ = os;
    a.orient_cos_ = oc;
  }

  // The next waypoint: from the network's action once it has one, else hold position and frame.
  o.have_waypoint = false;
  if (o.have_subject && e.valid && !o.mission_done) {
    const double ahead_s = a.planner_.step_s;
    Vec3 q = a.subject_filter_.predict(ahead_s);
    q.z += a.config_.subject_height_m / 2.0;
    // The segment's style picks the planner's rules (shot_planner.hpp, PlanRules, plan_rules_for).
    const StyleSegment& seg = a.style_.segments[a.vision_.segment < kMaxSegments ? a.vision_.segment : 0];
    const double lost_s = visible ? 0.0 : static_cast<double>(ctx.release_ns - o.subject_last_seen_ns) * 1e-9;
    const PlanRules rules = look_back_if_more_to_fly(
        seg.style < kNumStyles ? plan_rules_for(static_cast<Style>(seg.style)) : PlanRules{},
        static_cast<std::size_t>(a.vision_.segment) + 1 < a.style_.n_segments, lost_s);
    // The demo's viewpoint on the subject (style file start_orient), where it and the subject's
    // heading are known.
    Viewpoint viewpoint{};
    const bool have_viewpoint = a.orientation_.have_heading() && (seg.start_orient[0] != 0.0f || seg.start_orient[1] != 0.0f);
    if (have_viewpoint) {
      viewpoint.subject_heading_rad = a.orientation_.heading_rad();
      viewpoint.phi_rad = rt::det::atan2(seg.start_orient[0], seg.start_orient[1]);
    }
    // A held fly-by line is aimed at the subject's place at the segment's pass (shot_planner.hpp).
    a.held_line_.pass_in_s = kFlyByPassAt * seg.duration_s - segment_elapsed_s;
    a.held_line_.subject_velocity_m_s = o.subject_velocity_m_s;
    a.held_orbit_.segment_s = seg.duration_s;  // a held orbit sweeps at least kOrbitMinSweepRad in it
    const Waypoint wp =
        plan_next_waypoint(a.config_, a.planner_, pose, q, a.have_action_ ? &a.action_ : nullptr, rules,
                           have_viewpoint ? &viewpoint : nullptr, &a.held_line_, visible, &a.held_orbit_,
                           &o.subject_velocity_m_s);
    o.waypoint = wp;
    o.have_waypoint = true;
    o.action = a.have_action_ ? a.action_ : Action{};
    ++a.stats_.waypoints;
  }
  ctx.add_work(work);

  // What vision decided this frame, compared in replay.
  std::uint8_t rec[128] = {};
  std::size_t k = 0;
  auto f32 = [&](double v) {
    hal::dji::wire::put_f32(rec + k, static_cast<float>(v));
    k += 4;
  };
  rec[k++] = static_cast<std::uint8_t>((visible ? 1 : 0) | (o.have_waypoint ? 2 : 0) | (o.mission_done ? 4 : 0) |
                                       (a.new_snippet_ ? 8 : 0));
  rec[k++] = o.segment;
  rec[k++] = 0;
  rec[k++] = 0;
  f32(a.features_.box.cx);
  f32(a.features_.box.cy);
  f32(a.features_.box.w);
  f32(a.features_.box.h);
  f32(o.subject_feet_m.x);
  f32(o.subject_feet_m.y);
  f32(o.subject_feet_m.z);
  for (double w : o.action.w) f32(w);
  for (double v : o.action.v) f32(v);
  f32(o.action.s);
  f32(o.waypoint.position_m.x);
  f32(o.waypoint.position_m.y);
  f32(o.waypoint.position_m.z);
  f32(o.waypoint.yaw_rad);
  f32(o.waypoint.gimbal_pitch_rad);
  for (float p : o.live_probability) f32(p);
  ctx.emit(rt::RecordType::kState, channel::kStateVision, rec, k);
}

void CameraMotionTask::commit(rt::TaskContext&) {
  app_->vision_slot_.pending() = app_->vision_;
  app_->vision_slot_.publish();
}

}  // namespace imitfilm::film::app
