#include "film/perception/front_end.hpp"

namespace imitfilm::film {

const char* to_string(FrontEndStatus s) {
  switch (s) {
    case FrontEndStatus::kOk: return "ok";
    case FrontEndStatus::kBadFrame: return "frame is empty, too large, or differs in size from the first";
    case FrontEndStatus::kBadBox: return "the subject box does not lie inside the image";
    case FrontEndStatus::kNotStarted: return "front end not started (no first frame and box)";
    case FrontEndStatus::kKltError: return "KLT failed";
  }
  return "unknown";
}

bool FrontEnd::configure(const FrontEndConfig& c) {
  if (klt::validate(c.klt) != klt::Status::kOk) return false;
  if (!tracks_.configure(c.tracks)) return false;
  if (!subject_.configure(c.subject)) return false;
  cfg_ = c;
  started_ = false;
  stage_ = Stage::kIdle;
  cur_ = 0;
  return true;
}

klt::SubjectBox FrontEnd::klt_box() const {
  klt::SubjectBox b;
  if (subject_.state() == TrackerState::kTracking) {
    const PixelBox& p = subject_.box();
    b = klt::SubjectBox{p.cx - p.w / 2, p.cy - p.h / 2, p.w, p.h, true};
  }
  return b;
}

FrontEndStatus FrontEnd::start(const klt::ImageView& frame, const PixelBox& box) {
  started_ = false;
  if (pyr_[0].build(frame, cfg_.klt.levels, cfg_.klt.win) != klt::Status::kOk) return FrontEndStatus::kBadFrame;
  width_ = frame.width;
  height_ = frame.height;
  cur_ = 0;
  subject_.reset();  // the operator's box starts a new track
  if (!subject_.set_box(box, width_, height_)) return FrontEndStatus::kBadBox;
  if (tracks_.reset(pyr_[0], klt_box()) != klt::Status::kOk) return FrontEndStatus::kKltError;
  started_ = true;
  stage_ = Stage::kIdle;
  return FrontEndStatus::kOk;
}

FrontEndStatus FrontEnd::step(const klt::ImageView& frame, float dt_s, const PixelBox* detector_box, double orient_sin,
                              double orient_cos, FrameFeatures& out) {
  FrontEndStatus st = begin_frame(frame);
  if (st != FrontEndStatus::kOk) return st;
  std::uint32_t work = 0;
  st = track_subject(detector_box, work);
  if (st != FrontEndStatus::kOk) return st;
  return track_background(dt_s, orient_sin, orient_cos, out);
}

FrontEndStatus FrontEnd::begin_frame(const klt::ImageView& frame) {
  if (!started_) return FrontEndStatus::kNotStarted;
  stage_ = Stage::kIdle;
  if (frame.width != width_ || frame.height != height_) return FrontEndStatus::kBadFrame;
  if (pyr_[1 - cur_].build(frame, cfg_.klt.levels, cfg_.klt.win) != klt::Status::kOk) return FrontEndStatus::kBadFrame;
  stage_ = Stage::kFrame;
  return FrontEndStatus::kOk;
}

FrontEndStatus FrontEnd::track_subject(const PixelBox* detector_box, std::uint32_t& work) {
  work = 0;
  if (!started_) return FrontEndStatus::kNotStarted;
  if (stage_ != Stage::kFrame) return FrontEndStatus::kBadFrame;
  // The subject first, so the background tracks exclude where it is now.
  subject_.step(pyr_[cur_], pyr_[1 - cur_], cfg_.klt);
  if (detector_box != nullptr) subject_.set_box(*detector_box, width_, height_);
  subject_work_ = subject_.work_last_step();
  work = subject_work_;
  stage_ = Stage::kSubject;
  return FrontEndStatus::kOk;
}

FrontEndStatus FrontEnd::track_background(float dt_s, double orient_sin, double orient_cos, FrameFeatures& out) {
  if (!started_) return FrontEndStatus::kNotStarted;
  if (stage_ != Stage::kSubject) return FrontEndStatus::kBadFrame;
  stage_ = Stage::kIdle;
  const int next = 1 - cur_;
  if (tracks_.step(pyr_[cur_], pyr_[next], klt_box(), cfg_.klt, dt_s, field_) != klt::Status::kOk) {
    return FrontEndStatus::kKltError;
  }
  cur_ = next;
  out.bg = field_.values;
  out.subject_visible = subject_.state() == TrackerState::kTracking;
  out.box = subject_.box();
  if (out.subject_visible) {
    out.fg = make_fg_feature(out.box.cx, out.box.cy, out.box.w, out.box.h, width_, height_, orient_sin, orient_cos);
  } else {
    // An invisible subject: zero box, orientation kept (the training features do the same).
    out.fg = make_fg_feature(0, 0, 0, 0, width_, height_, orient_sin, orient_cos);
  }
  out.background_tracks = tracks_.size();
  out.work = subject_work_ + static_cast<std::uint32_t>(2 * tracks_.stats().tracked + 2 * tracks_.stats().lost_klt +
                                                         2 * tracks_.stats().lost_fb);
  return FrontEndStatus::kOk;
}

}  // namespace imitfilm::film
