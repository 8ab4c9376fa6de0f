#pragma once
// The camera path a closed-loop flight actually flew (poses recorded from DroneVehicle::camera_pose()
// on the flight's clock), read back at any time, and the ground truth of the frames captured along
// it, so sim::check_style() can judge the flown trajectory (SCL-020..023). Host only.

#include <cstddef>
#include <vector>

#include "sim/closed_loop/imitation_scene.hpp"
#include "sim/geometry/style.hpp"
#include "sim/groundtruth/frame_truth.hpp"

namespace imitfilm::sim {

class FlownTrack {
 public:
  // Times must increase strictly; a pose at or before the last time (or a non-finite time) is
  // ignored and counted in rejected().
  void add(double t_s, const CameraPose& pose);
  // Linear in position and pitch, yaw along the shorter arc (result wrapped to (-pi, pi]), clamped to
  // the first / last pose outside [start_s, end_s]. Throws std::logic_error on an empty track.
  CameraPose at(double t_s) const;
  bool empty() const { return times_.empty(); }
  double start_s() const { return times_.empty() ? 0.0 : times_.front(); }
  double end_s() const { return times_.empty() ? 0.0 : times_.back(); }
  std::size_t size() const { return times_.size(); }
  std::size_t rejected() const { return rejected_; }

 private:
  std::vector<double> times_;
  std::vector<CameraPose> poses_;
  std::size_t rejected_ = 0;
};

// Ground truth of each captured frame i at frame_times_s[i] with the camera on `track`: box,
// visibility, orientation, the action by central differences of the track, style label
// frame_styles[i]; the segment index counts the style changes along the frames. Throws
// std::invalid_argument when the two vectors differ in length or the track is empty.
std::vector<FrameTruth> flight_truths(const ImitationScene& scene, const FlownTrack& track,
                                      const std::vector<double>& frame_times_s, const std::vector<Style>& frame_styles);

}  // namespace imitfilm::sim
