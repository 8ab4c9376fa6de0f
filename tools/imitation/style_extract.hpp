#pragma once
// Style extraction (paper sections 4.1-4.2 and 4.5) on the shipped integer networks, the same code
// the flight binary runs: per-frame features -> 8-frame snippets every 4 frames -> embeddings -> the
// per-snippet probability curve of the five styles -> the segments (demo_segmentation.hpp, each cut
// then moved to where the framing changes, framing_cut.hpp; or the paper's 0.6 cut rule) -> a style file with each segment's style feature. Host only (OpenCV reads videos). Errors throw std::runtime_error with a
// message that says what was wrong and what to do.

#include <array>
#include <string>
#include <vector>

#include "film/style/style_file.hpp"
#include "tools/imitation/demo_detections.hpp"
#include "tools/imitation/demo_segmentation.hpp"
#include "tools/imitation/demo_video.hpp"

namespace imitfilm::imitation {

// How demos are cut into segments (demo_segmentation.hpp's ChangePointParams): the shipped values,
// or `--cut-penalty` / `--least-p` of imitfilm style, imitate and closed-loop, so the trade-off
// between cutting single-style demos and finding mixed boundaries can be explored with any model
// set (model_set.hpp) without a build. One choice per process, made before the first demo is read.
void use_segmentation(const ChangePointParams& params);
const ChangePointParams& segmentation_in_use();
// The two values the command line sets (tools/imitfilm/demo_reading_options.hpp): false, with
// `error` naming the option, for one out of range (penalty 0..1000, least p 0..1, NaN), and then
// nothing changes.
bool choose_segmentation(double cut_penalty, double least_p, std::string& error);
inline constexpr const char* kCutPenaltyHelp =
    "the log-probability a cut in a demo must gain, 0..1000 (default 3; higher cuts single-style demos less and finds fewer mixed boundaries)";
inline constexpr const char* kLeastPHelp =
    "the least probability each segment of a cut demo must have under its style, 0..1 (default 0.6; 0: off)";

struct StyleExtraction {
  int frames = 0;
  double fps = 4.0;
  std::size_t snippets = 0;
  std::vector<double> curve_t_s;                 // end time of each snippet
  std::vector<std::array<float, 5>> curve;       // probabilities per snippet (from its segment's start)
  std::vector<double> cut_t_s;                   // where the segmentation cut (to the frame)
  film::StyleFile file{};                        // the segments, with their style features
  // A video's own frame rate, size and frame count (0 when read from labels); its frames were
  // taken at 4 fps and scaled to 640x480 (demo_video.hpp).
  double source_fps = 0.0;
  int source_width = 0, source_height = 0, source_frames = 0;
  int detections_used = -1;  // frames that took a detector's box (-1: no detections given)
};

// From per-frame features (frames x 6 and frames x 128, frame-major). `segment` false: one segment
// over the whole sequence (classification of footage that is known to be one shot).
// `action` (frames x 7, optional): the demo camera's own action per frame where it is known (the
// simulator's labels); each segment's initial action is then that of its first snippet. The framing
// (median on-screen subject height) comes from the FG features.
enum class Segmenter {
  kChangePoints,  // the best segmentation of the whole demo (demo_segmentation.hpp): the default
  kPaperRule,     // the paper's running 0.6 drop rule (film/style/segmenter.hpp), for comparison
};
StyleExtraction classify_features(const std::vector<float>& fg, const std::vector<float>& bg, int frames, double fps,
                                  bool segment = true, const std::vector<float>* action = nullptr,
                                  Segmenter segmenter = Segmenter::kChangePoints);
// Where the demo camera's motion (each segment's initial action: the camera's action at its first
// snippet) and the subject's orientation (the FG feature's (sin, cos)) come from.
enum class DemoMotion {
  kLabels,     // the simulator's labels: the true camera motion and orientation (a simulated demo only)
  kEstimated,  // estimated from the video (demo_camera_motion.hpp, demo_subject_orientation.hpp): all a video has
};
const char* to_string(DemoMotion a);
// "labels" or "estimated"; false for anything else.
bool parse_demo_motion(const char* text, DemoMotion& out);

// From the simulator's labels file and exact frames (the features the models were trained on).
StyleExtraction extract_style_from_labels(const std::string& labels_path, Segmenter segmenter = Segmenter::kChangePoints,
                                          DemoMotion motion = DemoMotion::kLabels);
// The smallest first box a demo video may be given, in pixels each way. A demo that starts on its
// subject far away (a fly-by or fly-through from 26 to 105 m) starts on a box 1.7 to 5.2 px wide: with
// the 6 px the flight's tracker asks of an operator's box, 13 of 50 rendered demos were refused;
// from 1.5 px all 50 are read, 46 of them right (tools/imitation/README.md, "From a plain video").
inline constexpr double kMinDemoBoxPx = 1.5;
// True when the box (x, y, w, h, top-left, pixels) lies in the 640x480 image and is at least
// kMinDemoBoxPx wide and high.
bool demo_box_fits(const double box[4]);
// From a video (any size, at least 4 fps: demo_video.hpp) and the subject's first box in its own
// pixels (x, y, w, h, top-left): median flow; the camera motion and the subject's orientation are
// estimated (DemoMotion::kEstimated).
StyleExtraction extract_style_from_video(const std::string& video_path, const double box[4],
                                         Segmenter segmenter = Segmenter::kChangePoints);
// The same from a video already read (read_demo_video), the box in the video's own pixels.
StyleExtraction extract_style_from_video(const DemoVideo& video, const double box[4],
                                         Segmenter segmenter = Segmenter::kChangePoints);
// The same with a detector's boxes (demo_detections.hpp), handed to the front end's detector port
// on the frames that have one (the tracker follows the subject in between). `box` may be null
// when the detections have one on the first frame; it is then the first box.
StyleExtraction extract_style_from_video(const DemoVideo& video, const double* box, const DemoDetections* detections,
                                         Segmenter segmenter = Segmenter::kChangePoints);
// The same, the detections read from `detections_path` (read_demo_detections) where it is not null.
StyleExtraction extract_style_from_video_and_detections(const DemoVideo& video, const double* box, const char* detections_path,
                                                        Segmenter segmenter = Segmenter::kChangePoints);

// Writes the style file atomically (FILE.partial, then rename). Throws on failure.
void write_style_file(const film::StyleFile& f, const std::string& path);
// Reads and checks a style file. Throws with the reason (version, CRC, truncation...).
film::StyleFile read_style_file(const std::string& path, std::vector<std::uint8_t>* raw = nullptr);

}  // namespace imitfilm::imitation
