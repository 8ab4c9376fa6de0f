#include "sim/closed_loop/flown_track.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace imitfilm::sim {

void FlownTrack::add(double t_s, const CameraPose& pose) {
  if (!std::isfinite(t_s) || (!times_.empty() && !(t_s > times_.back()))) {
    ++rejected_;
    return;
  }
  times_.push_back(t_s);
  poses_.push_back(pose);
}

CameraPose FlownTrack::at(double t_s) const {
  if (times_.empty()) throw std::logic_error("FlownTrack::at on an empty track");
  if (!(t_s > times_.front())) return poses_.front();  // also a NaN time
  if (t_s >= times_.back()) return poses_.back();
  const auto it = std::upper_bound(times_.begin(), times_.end(), t_s);
  const std::size_t i = static_cast<std::size_t>(it - times_.begin());  // times_[i-1] <= t < times_[i]
  const CameraPose& a = poses_[i - 1];
  const CameraPose& b = poses_[i];
  const double f = (t_s - times_[i - 1]) / (times_[i] - times_[i - 1]);
  CameraPose p;
  p.position_m = a.position_m + f * (b.position_m - a.position_m);
  p.yaw_rad = wrap_angle(a.yaw_rad + f * wrap_angle(b.yaw_rad - a.yaw_rad));
  p.pitch_rad = a.pitch_rad + f * (b.pitch_rad - a.pitch_rad);
  p.roll_rad = a.roll_rad + f * (b.roll_rad - a.roll_rad);
  return p;
}

std::vector<FrameTruth> flight_truths(const ImitationScene& scene, const FlownTrack& track,
                                      const std::vector<double>& frame_times_s,
                                      const std::vector<Style>& frame_styles) {
  if (frame_times_s.size() != frame_styles.size()) {
    throw std::invalid_argument("flight_truths: one style label per frame time is needed");
  }
  if (track.empty()) throw std::invalid_argument("flight_truths: the flown track is empty");
  const std::function<CameraPose(double)> pose_at = [&track](double t) { return track.at(t); };
  std::vector<FrameTruth> out;
  out.reserve(frame_times_s.size());
  int segment = 0;
  for (std::size_t i = 0; i < frame_times_s.size(); ++i) {
    if (i > 0 && frame_styles[i] != frame_styles[i - 1]) ++segment;
    out.push_back(frame_truth_at(scene.scene(), scene.subject(), scene.look(), scene.camera(), pose_at,
                                 static_cast<int>(i), frame_times_s[i], frame_styles[i], segment));
  }
  return out;
}

}  // namespace imitfilm::sim
