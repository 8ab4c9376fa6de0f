#pragma once
// The demo camera's own motion, estimated from the demo video alone (tools/imitation/README.md,
// "The demo camera's action from the video").
//
// A flight starts each segment from the demo camera's action a_t = (w, v, s) at the segment's
// first snippet (style file `initial_action`): the action network mostly continues the action it
// is given. The simulator's labels carry that action; a plain video does not, and without it the
// flights start from hover and imitate poorly (closed loop, session 15: 22 of 50 single-style
// flights classified right instead of 46). This estimates w and v frame by frame from the
// background feature the style networks already use, the 8 x 8 KLT motion field (DESIGN.md
// section 4), with the instantaneous motion-field equations of a pinhole camera
// (Longuet-Higgins and Prazdny 1980):
//
//   x' = (-Tx + x Tz) / Z + Wx x y - Wy (1 + x^2) + Wz y
//   y' = (-Ty + y Tz) / Z + Wx (1 + y^2) - Wy x y - Wz x
//
// in normalised image coordinates (x, y), camera-frame velocity T and angular velocity W, depth Z
// per cell unknown. For a candidate translation direction t, the flow across the line through
// each cell's focus-of-expansion direction is rotation alone, linear in W: the direction and W
// with the least residual win (a fixed grid of directions, then a finer one around the best: a
// bounded search, no iteration to convergence). The sign of t makes the depths positive.
//
// The action is expressed in the heading frame (sim/README.md, "Frames"), which needs the camera's
// tilt. Two cues give it, fitted together over the frames around (least squares over a window):
// a gimbal camera does not roll, so its yaw turns about the vertical and in the camera frame its
// angular velocity lies along (0, -cos pitch, sin pitch); and a camera that translates is taken to
// fly level, so its direction of travel lies on the horizon. Where neither shows (a hovering camera
// that hardly turns), `kDefaultPitchRad` is assumed. The level-flight cue makes v's vertical part
// zero wherever it decides the tilt: a climbing demo is read as level.
//
// Host only (Eigen); bounded loops; inputs are the features of classify_features.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace imitfilm::imitation {

// The tilt assumed where the motion does not show it: the median gimbal pitch of the simulator's
// single-style demos (300 demos, seeds 100-159, every 4th frame) is -16.9 degrees (10th / 90th
// percentile -39 / -7).
inline constexpr double kDefaultPitchRad = -0.3;

struct DemoCameraMotion {
  // frames x 7, frame-major: w (3, rad/s, heading frame), v (3, unit direction, heading frame;
  // zero where the camera hardly translates), s (the box height / image height of the FG feature).
  // Frame 0 has no motion field and copies frame 1.
  std::vector<float> action;
  std::vector<float> pitch_rad;        // per frame: the tilt the conversion to the heading frame used
  std::vector<unsigned char> tilt_seen;  // per frame: that tilt came from the camera's turning or travel
  // per frame: the camera's speed over its height above the ground (1/s), from the cells that see
  // the ground below the horizon; 0 where unknown (not translating, too few ground cells).
  std::vector<float> speed_over_height;
};

// One frame's motion in the camera frame (x right, y down, z optical), from one motion field
// (128 values, image widths / heights per second; a cell of exactly zero is one without tracks).
struct CameraFrameMotion {
  bool ok = false;          // enough cells to solve
  double w[3] = {0, 0, 0};  // angular velocity, rad/s
  double t[3] = {0, 0, 0};  // unit translation direction (zero when `translating` is false)
  bool translating = false; // the translational flow stands out from the residual
  double residual = 0.0;    // RMS of the unexplained flow, normalised units per second
};
CameraFrameMotion solve_camera_frame_motion(const float* const* bg_frames, int count);

// Columns: the camera's axes (x right, y down, z optical) in the heading frame of a camera tilted by
// `pitch_rad` (sim/README.md, "Frames"; sim::CameraPose with yaw 0).
Eigen::Matrix3d heading_from_camera(double pitch_rad);

// Every frame of a demo: fg frames x 6, bg frames x 128 (classify_features' inputs).
DemoCameraMotion estimate_demo_camera_motion(const std::vector<float>& fg, const std::vector<float>& bg, int frames);

}  // namespace imitfilm::imitation
