#pragma once
// The perception front end of the vision task (DESIGN.md section 4), the same code for a demo video
// on the host and for the drone's camera in flight: per frame it builds the pyramid, steps the
// background tracks and computes the 8 x 8 motion field (128 values), tracks the subject box by
// median flow (or takes a box from an external detector or from labels), and writes the 6-value
// foreground feature. Everything is inside the object (about 9 MiB: two pyramids): static storage.

#include <cstdint>

#include "film/features/features.hpp"
#include "film/perception/subject_tracker.hpp"
#include "kernels/klt/motion_field.hpp"
#include "kernels/klt/pyramid.hpp"
#include "kernels/klt/tracks.hpp"

namespace imitfilm::film {

enum class FrontEndStatus : std::uint8_t {
  kOk,
  kBadFrame,        // empty, too large, or a size different from the first frame
  kBadBox,          // the first box does not lie in the image
  kNotStarted,      // step() before start()
  kKltError,
};
const char* to_string(FrontEndStatus s);

struct FrontEndConfig {
  klt::KltParams klt{};            // window 21, 3 levels, 30 iterations, as the paper's OpenCV setup
  klt::TrackConfig tracks{};       // 16 tracks per cell: 1024 background tracks
  SubjectTrackerConfig subject{};
};

struct FrameFeatures {
  FgFeature fg{};
  BgFeature bg{};
  PixelBox box{};
  bool subject_visible = false;
  int32_t background_tracks = 0;
  std::uint32_t work = 0;  // KLT point tracks this frame (the task's work units)
};

class FrontEnd {
 public:
  bool configure(const FrontEndConfig& c);  // also forgets the track: start() must come next
  // The first frame and the operator's box.
  FrontEndStatus start(const klt::ImageView& frame, const PixelBox& box);
  // The next frame, dt_s after the previous one. `detector_box` (may be null) replaces the tracker's
  // estimate when an external detector saw the subject. (orient_sin, orient_cos) is the subject's
  // orientation relative to the camera, from the caller's estimator or from labels.
  FrontEndStatus step(const klt::ImageView& frame, float dt_s, const PixelBox* detector_box, double orient_sin,
                      double orient_cos, FrameFeatures& out);
  // The same step in its three parts, for the flight's three vision tasks (camera_frame,
  // subject_track, klt_motion_field); step() is exactly begin_frame + track_subject +
  // track_background. Each part does nothing (and says so) when called out of order.
  FrontEndStatus begin_frame(const klt::ImageView& frame);
  FrontEndStatus track_subject(const PixelBox* detector_box, std::uint32_t& work);
  FrontEndStatus track_background(float dt_s, double orient_sin, double orient_cos, FrameFeatures& out);
  bool started() const { return started_; }
  TrackerState subject_state() const { return subject_.state(); }
  const PixelBox& subject_box() const { return subject_.box(); }

 private:
  klt::SubjectBox klt_box() const;
  FrontEndConfig cfg_{};
  klt::Pyramid pyr_[2];
  int cur_ = 0;
  bool started_ = false;
  enum class Stage : std::uint8_t { kIdle, kFrame, kSubject } stage_ = Stage::kIdle;
  std::uint32_t subject_work_ = 0;
  int32_t width_ = 0, height_ = 0;
  klt::TrackManager tracks_;
  SubjectTracker subject_;
  klt::MotionField field_{};
};

}  // namespace imitfilm::film
