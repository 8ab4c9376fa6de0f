#include "sim/closed_loop/imitation_scene.hpp"

#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sim/trajectories/aim.hpp"

namespace imitfilm::sim {

namespace {

// Keeps one keep-clear point per 1 m cell: a long flight would otherwise hand make_scene() hundreds
// of thousands of ring points. A dropped point lies within 1.42 m of a kept one.
class CellFilter {
 public:
  void add(const Vec3& p, std::vector<Vec3>& out) {
    const auto key = std::make_pair(static_cast<long>(std::floor(p.x())), static_cast<long>(std::floor(p.y())));
    if (cells_.insert(key).second) out.push_back(p);
  }

 private:
  std::set<std::pair<long, long>> cells_;
};

}  // namespace

ImitationScene::ImitationScene(const ImitationSceneSpec& spec)
    : spec_(spec), camera_(PinholeCamera::zenmuse_x3_640x480()) {
  if (!(spec.duration_s >= kMinDurationS && spec.duration_s <= kMaxDurationS)) {
    throw std::invalid_argument("imitation scene duration must be within 1-600 s");
  }
  // Salts differ from sim/dataset/clip.cpp's, so scene seed N is not the world of demo clip N.
  Rng root(spec.seed);
  Rng subject_rng = root.fork(11), look_rng = root.fork(12), start_rng = root.fork(13), scene_rng = root.fork(14);

  // A walking subject with a follow clip's calm heading: never stops, never runs.
  SubjectConfig sc = SubjectTrack::random_config(subject_rng, 0.0);
  sc.run_probability = 0.0;
  sc.wander_scale = 0.5;
  subject_ = std::make_unique<SubjectTrack>(sc, spec.duration_s, subject_rng.fork(1));
  look_ = random_person_look(look_rng);

  // The operator's start pose.
  const double distance_m = start_rng.uniform(7.0, 10.0);
  const double bearing_rad = start_rng.uniform(-kPi, kPi);
  const double height_m = start_rng.uniform(3.0, 5.0);
  const Vec3 feet = subject_->at(0.0).position_m;
  const Vec3 cam(feet.x() + distance_m * std::cos(bearing_rad), feet.y() + distance_m * std::sin(bearing_rad),
                 height_m);
  start_ = aim_at(cam, Vec3(feet.x(), feet.y(), 0.5 * sc.height_m), Framing{});

  // Keep clear (at ground level, so even low obstacles are kept away): the subject's whole path,
  // rings of 3-12 m around it where the drone will fly (an orbit, a follow or a fly-by leash), the
  // start pose and the line of sight from it.
  std::vector<Vec3> keep;
  for (double t = -1.0; t <= spec.duration_s + 1.0; t += 0.25) {
    Vec3 p = subject_->at(t).position_m;
    p.z() = 0.0;
    keep.push_back(p);
  }
  CellFilter cells;
  for (double t = -1.0; t <= spec.duration_s + 1.0; t += kRingPeriodS) {
    const Vec3 s = subject_->at(t).position_m;
    for (double r : kRingRadiiM) {
      for (int k = 0; k < kRingPoints; ++k) {
        const double a = 2.0 * kPi * k / kRingPoints;
        cells.add(Vec3(s.x() + r * std::cos(a), s.y() + r * std::sin(a), 0.0), keep);
      }
    }
  }
  const Vec3 start_ground(cam.x(), cam.y(), 0.0);
  const Vec3 feet_ground(feet.x(), feet.y(), 0.0);
  for (double a : {0.0, 0.25, 0.5, 0.75}) keep.push_back(start_ground + a * (feet_ground - start_ground));
  scene_ = std::make_unique<Scene>(make_scene(scene_rng, keep, spec.scene));
}

}  // namespace imitfilm::sim
