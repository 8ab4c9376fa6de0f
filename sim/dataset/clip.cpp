#include "sim/dataset/clip.hpp"

#include <cmath>
#include <stdexcept>

namespace imitfilm::sim {

namespace {

// Styles that film a moving subject from a fixed leash need it to keep walking; the others let it
// stop and turn in place.
double stop_probability(const std::vector<Segment>& plan) {
  for (const Segment& s : plan) {
    if (s.style == Style::kFollow || s.style == Style::kSuperDolly) return 0.0;
  }
  return 0.25;
}
bool calm_heading(const std::vector<Segment>& plan) { return stop_probability(plan) == 0.0; }

}  // namespace

Clip::Clip(const ClipSpec& spec) : spec_(spec), camera_(PinholeCamera::zenmuse_x3_640x480()) {
  if (!(spec.duration_s >= kMinDurationS && spec.duration_s <= kMaxDurationS)) {
    throw std::invalid_argument("clip duration must be within 1-600 s");
  }
  if (!(spec.fps > 0.0 && spec.fps <= 120.0)) throw std::invalid_argument("clip fps must be within (0, 120]");
  frame_count_ = std::max(1, static_cast<int>(std::lround(spec.duration_s * spec.fps)));
  if (spec.lead_in) {
    if (!spec.style || *spec.lead_in == *spec.style) {
      throw std::invalid_argument("a later shot's lead-in must be of another style than its single-style clip");
    }
    if (!(spec.lead_in_s > 0.0 && spec.lead_in_s <= kMaxDurationS)) throw std::invalid_argument("lead-in must be within (0, 600] s");
    start_s_ = spec.lead_in_s;
  }
  const double end_s = start_s_ + spec.duration_s;  // the world runs from 0 (the lead-in's start) to here

  Rng root(spec.seed);
  Rng plan_rng = root.fork(1), subject_rng = root.fork(2), traj_rng = root.fork(3), scene_rng = root.fork(4),
      look_rng = root.fork(5);
  std::vector<Segment> plan;
  if (spec.lead_in) {
    plan.push_back({*spec.lead_in, 0.0, start_s_});
    plan.push_back({*spec.style, start_s_, end_s});
  } else if (spec.style) {
    plan.push_back({*spec.style, 0.0, spec.duration_s});
  } else {
    plan = Trajectory::random_plan(spec.duration_s, plan_rng, spec.mixed_segments);
  }
  SubjectConfig sc = SubjectTrack::random_config(subject_rng, stop_probability(plan));
  if (calm_heading(plan)) sc.wander_scale = 0.5;
  subject_ = std::make_unique<SubjectTrack>(sc, end_s, subject_rng.fork(1));
  if (spec.style && !spec.lead_in) {
    trajectory_ = std::make_unique<Trajectory>(Trajectory::single(*spec.style, *subject_, spec.duration_s, traj_rng));
  } else {
    trajectory_ = std::make_unique<Trajectory>(Trajectory::mixed(plan, *subject_, traj_rng));
  }
  look_ = random_person_look(look_rng);

  // Keep obstacles off the camera path, the subject's path and the line of sight between them.
  std::vector<Vec3> keep;
  for (double t = start_s_ - 1.0; t <= end_s + 1.0; t += 0.25) {
    const Vec3 c = trajectory_->at(t).position_m;
    Vec3 s = subject_->at(t).position_m;
    s.z() = sc.height_m;
    keep.push_back(c);
    keep.push_back(s);
    for (double a : {0.25, 0.5, 0.75}) keep.push_back(s + a * (c - s));
  }
  scene_ = std::make_unique<Scene>(make_scene(scene_rng, keep, spec.scene));
  renderer_ = std::make_unique<Renderer>(*scene_, camera_);
}

FrameTruth Clip::truth(int i) const {
  const ClipWorld w{scene_.get(), subject_.get(), &look_, trajectory_.get(), &camera_};
  return frame_truth(w, i, frame_time_s(i));
}

void Clip::render(int i, cv::Mat& out) {
  const double t = frame_time_s(i);
  person_.clear();
  person_boxes(subject_->at(t), subject_->config().height_m, look_, person_);
  renderer_->render(trajectory_->at(t), person_, out);
}

}  // namespace imitfilm::sim
