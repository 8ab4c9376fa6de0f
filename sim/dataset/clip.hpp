#pragma once
// One clip's world, built deterministically from (style or mixed, seed, duration): the subject's
// path, the camera trajectory, then the scene with its obstacles kept clear of both paths and of the
// line of sight. Frames are at t_i = i / fps, i = 0 .. round(duration * fps) - 1.

#include <memory>
#include <optional>
#include <vector>

#include "sim/groundtruth/frame_truth.hpp"

namespace imitfilm::sim {

struct ClipSpec {
  std::optional<Style> style;  // nullopt: mixed
  std::uint64_t seed = 1;
  double duration_s = 20.0;
  double fps = 4.0;
  int mixed_segments = 0;      // 0: random 2 or 3
  // A later shot (single style only): the camera first flies lead_in_s of a shot of this style, the
  // clip's shot is planned from where that leaves it and blended in as in a mixed demo, and frame 0
  // is at the hand-over (t = lead_in_s). Unset: the shot starts from its own start.
  std::optional<Style> lead_in;
  double lead_in_s = 0.0;
  SceneConfig scene;
};

class Clip {
 public:
  static constexpr double kMinDurationS = 1.0;
  static constexpr double kMaxDurationS = 600.0;

  // Throws std::invalid_argument for a duration outside [kMinDurationS, kMaxDurationS], fps <= 0, or a
  // lead-in that is not of another style than a single-style clip's, or outside (0, kMaxDurationS].
  explicit Clip(const ClipSpec& spec);
  Clip(const Clip&) = delete;
  Clip& operator=(const Clip&) = delete;

  int frame_count() const { return frame_count_; }
  double frame_time_s(int i) const { return start_s_ + i / spec_.fps; }
  FrameTruth truth(int i) const;
  // Renders frame i into `out` (CV_8UC1 640x480).
  void render(int i, cv::Mat& out);

  const ClipSpec& spec() const { return spec_; }
  const char* style_name() const { return spec_.style ? to_string(*spec_.style) : "mixed"; }
  const Trajectory& trajectory() const { return *trajectory_; }
  const SubjectTrack& subject() const { return *subject_; }
  const Scene& scene() const { return *scene_; }
  const PinholeCamera& camera() const { return camera_; }
  const PersonLook& look() const { return look_; }

 private:
  ClipSpec spec_;
  int frame_count_;
  double start_s_ = 0.0;  // the time of frame 0: the lead-in's length for a later shot
  PinholeCamera camera_;
  PersonLook look_;
  std::unique_ptr<SubjectTrack> subject_;
  std::unique_ptr<Trajectory> trajectory_;
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<Renderer> renderer_;
  std::vector<Box> person_;
};

}  // namespace imitfilm::sim
