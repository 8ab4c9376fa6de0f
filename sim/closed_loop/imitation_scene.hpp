#pragma once
// The new scene of an imitation flight, built deterministically from a seed: a subject that keeps
// walking (no stops, calm heading, no running) so every style is flyable, the person's look, the
// operator's start pose for the drone, and a scene whose obstacles are kept clear of the subject's
// path and of the zone the drone will fly in (SCL-010..013). No camera trajectory: the drone flies it.
// Host only.

#include <cstdint>
#include <memory>

#include "sim/geometry/camera.hpp"
#include "sim/world/person_model.hpp"
#include "sim/world/scene.hpp"
#include "sim/world/subject_track.hpp"

namespace imitfilm::sim {

struct ImitationSceneSpec {
  std::uint64_t seed = 1;
  double duration_s = 20.0;
  SceneConfig scene{};
};

class ImitationScene {
 public:
  static constexpr double kMinDurationS = 1.0;
  static constexpr double kMaxDurationS = 600.0;
  // The keep-clear zone: rings of these radii around the subject, every kRingPeriodS (SCL-012).
  static constexpr double kRingRadiiM[4] = {3.0, 6.0, 9.0, 12.0};
  static constexpr double kRingPeriodS = 0.5;
  static constexpr int kRingPoints = 32;

  // Throws std::invalid_argument for a duration outside [kMinDurationS, kMaxDurationS] (or NaN).
  explicit ImitationScene(const ImitationSceneSpec& spec);
  ImitationScene(const ImitationScene&) = delete;
  ImitationScene& operator=(const ImitationScene&) = delete;

  const Scene& scene() const { return *scene_; }
  const SubjectTrack& subject() const { return *subject_; }
  const PersonLook& look() const { return look_; }
  const PinholeCamera& camera() const { return camera_; }
  double subject_height_m() const { return subject_->config().height_m; }
  // Where the operator puts the drone before the shot (world ENU camera pose): 7-10 m from the
  // subject at t = 0 on a seeded bearing, 3-5 m up, facing it, the gimbal pitched so the subject's
  // mid-body is at the image centre.
  CameraPose start_pose() const { return start_; }
  double duration_s() const { return spec_.duration_s; }
  const ImitationSceneSpec& spec() const { return spec_; }

 private:
  ImitationSceneSpec spec_;
  PinholeCamera camera_;
  PersonLook look_;
  std::unique_ptr<SubjectTrack> subject_;
  std::unique_ptr<Scene> scene_;
  CameraPose start_;
};

}  // namespace imitfilm::sim
