#pragma once
// Subject tracking from the operator's first box (DESIGN.md section 4): median flow. A grid of points
// inside the box is tracked forward and backward with the project's KLT; the points whose
// forward-backward error is at most the median survive; the box moves by their median displacement
// and scales by the median ratio of their pairwise distances. An external detector's box, where one
// exists, replaces the estimate (the detector port). Fixed capacity, no allocation.
//
// A filmed person fills only part of its box and is often flat in colour, while the ground around it
// is textured; the KLT windows, and the pyramid's coarse levels most, then see mostly ground, and the
// points in the box follow the ground instead of the person (on 10 rendered follow shots the box was
// on the subject in 209 of their 800 frames). Two things keep it on the person:
// - a ring of points beside the box is tracked too, and its motion fitted (shift, expansion, shear:
//   fit_background); points in the box that moved with it are dropped before the medians, as long
//   as enough others remain (a subject moving with the background keeps every point, as before);
// - while the box's last move was small, only the pyramid's base level is tracked.
// - (box_sized_windows) a box smaller than the KLT window is tracked with windows of its own size.
// Measured on 50 rendered demos (tools/imitation/README.md, "From a plain video: far subjects and the tracker"):
// frames with the box on the subject 2154 -> 3045 of 3545, follow shots 209 -> 653 of 800; with
// box-sized windows (session 17, "Windows the size of the box"), 2939 -> 3134 of 3545 by that
// section's own count.

#include <array>
#include <cstdint>

#include "kernels/klt/pyramid.hpp"
#include "kernels/klt/tracker.hpp"

namespace imitfilm::film {

struct PixelBox {
  float cx = 0, cy = 0, w = 0, h = 0;  // centre and size, pixels
};

enum class TrackerState : std::uint8_t { kNoBox, kTracking, kLost };
const char* to_string(TrackerState s);

struct SubjectTrackerConfig {
  int32_t grid = 10;             // grid x grid points in the box (at most kMaxGrid)
  float margin = 0.1f;           // points keep this fraction of the box size from its edges
  int32_t min_points = 8;        // fewer reliable points than this: lost
  float max_scale_step = 1.35f;  // a scale change beyond this (or below its inverse) in one frame: lost
  float min_box_px = 6.0f;
  bool reject_background = true;  // drop points that moved with the ring outside the box (above)
  float background_tol = 0.25f;   // "moved with it": within this fraction of its motion, and at least 1 px
  int32_t fine_levels = 0;          // pyramid levels above the base used while the box's last move
  float fine_max_motion_px = 6.0f;  // was at most this many pixels; after a larger one, all of them
  // While the box is smaller than the KLT window, its points are tracked with windows the size of
  // its smaller side (odd, at least kMinBoxWindow), which then hold more of the subject than of the
  // ground around it; a step that loses the subject so is tracked again with the full window (so
  // its work can double). Off in flight, where the detector's box replaces the track and the work
  // bound counts one pass; on in the video path (tools/imitation/style_extract.cpp).
  bool box_sized_windows = false;
};

class SubjectTracker {
 public:
  static constexpr int32_t kMaxGrid = 12;
  static constexpr int32_t kMaxPoints = kMaxGrid * kMaxGrid;
  static constexpr int32_t kRingPoints = 16;  // 8 left of the box, 8 right of it
  static constexpr int32_t kMaxTracked = kMaxPoints + kRingPoints;
  static constexpr int32_t kMinBoxWindow = 5;

  bool configure(const SubjectTrackerConfig& c);  // also forgets the track (reset)
  // Forgets the track: no box, and no last move (the one piece of history a step uses). An
  // operator's first box starts from here, so a track and its replay start alike.
  void reset();
  // The operator's (or a detector's) box; false when it does not lie in a width x height image.
  bool set_box(const PixelBox& box, int32_t width, int32_t height);
  // Tracks the box from `prev` to `next`. Returns the new state.
  TrackerState step(const klt::Pyramid& prev, const klt::Pyramid& next, const klt::KltParams& params);

  TrackerState state() const { return state_; }
  const PixelBox& box() const { return box_; }
  int32_t reliable_points() const { return reliable_; }
  std::uint32_t work_last_step() const { return work_; }  // KLT point tracks (forward + backward)

 private:
  SubjectTrackerConfig cfg_{};
  PixelBox box_{};
  TrackerState state_ = TrackerState::kNoBox;
  // The background's displacement this step around the box, fitted to the ring's points as
  // x[0] + x[1] u + x[2] v (and y likewise), u and v the offset from the box centre over its size;
  // false where too few of them tracked.
  struct BackgroundFit {
    float x[3] = {0, 0, 0}, y[3] = {0, 0, 0};
  };
  bool fit_background(int32_t n, BackgroundFit& fit);
  // One pass of step(): with windows the size of the box (box_sized_windows) or the given ones.
  TrackerState track_once(const klt::Pyramid& prev, const klt::Pyramid& next, const klt::KltParams& params, bool box_sized);
  int32_t reliable_ = 0;
  PixelBox last_start_{};  // the box the last step started from
  bool has_last_start_ = false;
  std::uint32_t work_ = 0;
  std::array<klt::Point2f, kMaxTracked> p0_{}, p1_{}, pb_{};
  std::array<klt::PointStatus, kMaxTracked> s1_{}, sb_{};
  std::array<float, kMaxTracked> fb_{}, dx_{}, dy_{};
  std::array<int32_t, kMaxPoints> keep_{};
  std::array<int32_t, kMaxPoints> own_{};  // keep_ less the points that moved with the background
  std::array<float, kMaxPoints * (kMaxPoints - 1) / 2> ratios_{};
};

}  // namespace imitfilm::film
