#pragma once
// Ground truth of one frame, in the frames of sim/README.md ("Frames").

#include <cstdint>
#include <functional>
#include <vector>

#include "sim/geometry/camera.hpp"
#include "sim/geometry/style.hpp"
#include "sim/render/renderer.hpp"
#include "sim/trajectories/trajectory.hpp"
#include "sim/world/person_model.hpp"
#include "sim/world/scene.hpp"

namespace imitfilm::sim {

struct FrameTruth {
  int index = 0;
  double t_s = 0.0;
  // Camera.
  CameraPose camera;
  Vec3 camera_velocity_m_s = Vec3::Zero();  // world frame
  // Subject.
  Vec3 subject_position_m = Vec3::Zero();   // feet, world frame
  Vec3 subject_velocity_m_s = Vec3::Zero();
  double subject_yaw_rad = 0.0;             // facing direction
  double subject_smoothed_yaw_rad = 0.0;    // low-passed facing direction (the "heading" a follow keeps)
  double subject_height_m = 1.75;
  // Subject box in pixels (x, y top-left; clipped to the image), and the unclipped one.
  double box_x = 0, box_y = 0, box_w = 0, box_h = 0;
  double raw_box_x = 0, raw_box_y = 0, raw_box_w = 0, raw_box_h = 0;
  bool in_front = false;            // any part of the body in front of the camera
  double visible_fraction = 0.0;    // of 7 body sample points: in the image and not hidden by an object
  bool visible = false;             // clipped box not empty and visible_fraction >= 0.5
  // Of the same 7 points: in the image but hidden by an object (a building between camera and
  // subject). Truth for people reading a flight (hidden_by_scene below); not in the labels files.
  double occluded_fraction = 0.0;
  // Upper-body orientation relative to the camera: phi = yaw_subject - bearing(subject -> camera),
  // so phi = 0 faces the camera, |phi| = pi shows the back.
  double orient_sin = 0.0, orient_cos = 1.0;
  // Action a_t (sim/groundtruth/action.hpp).
  Vec3 action_w_rad_s = Vec3::Zero();
  Vec3 action_v_dir = Vec3::Zero();
  double action_s = 0.0;            // box_h / image height
  // Style label of the segment containing this frame.
  Style style = Style::kFlyBy;
  int segment = 0;
};

// The subject is not visible because the scene covers it, not because the camera looks elsewhere:
// at least half of its sample points lie in the picture, and objects hide enough of them.
inline bool hidden_by_scene(const FrameTruth& f) {
  return !f.visible && f.box_w > 0 && f.box_h > 0 && f.visible_fraction + f.occluded_fraction >= 0.5;
}

// Everything that produces a clip's frames and labels: world, subject, trajectory, camera.
struct ClipWorld {
  const Scene* scene;
  const SubjectTrack* subject;
  const PersonLook* look;
  const Trajectory* trajectory;
  const PinholeCamera* camera;
};

FrameTruth frame_truth(const ClipWorld& world, int index, double t_s);

// The same truth for any camera path (a flown trajectory in closed loop, sim/closed_loop): the
// camera pose and the action come from `pose_at` (central differences of it, like the clip's
// trajectory), the style label and segment are given. frame_truth() above is this with the clip's
// trajectory, bit for bit.
FrameTruth frame_truth_at(const Scene& scene, const SubjectTrack& subject, const PersonLook& look,
                          const PinholeCamera& camera, const std::function<CameraPose(double)>& pose_at, int index,
                          double t_s, Style style, int segment);

}  // namespace imitfilm::sim
