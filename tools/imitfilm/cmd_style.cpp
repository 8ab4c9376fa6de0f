// imitfilm style (--video FILE [--box x,y,w,h] [--detections FILE] | --labels FILE [--demo-motion labels|estimated]) [--out FILE.style] [--models DIR] [--cut-penalty X] [--least-p P] [--json]
//
// Style extraction from one demo video (paper sections 4.1-4.2 and 4.5): per-frame features, 8-frame
// snippets every 4 frames, the shipped integer autoencoders and style network (the same code the
// flight binary runs), the per-snippet probability curve of the five styles, the 0.6 cut rule for
// mixed demos, and a versioned style file with each segment's style feature.
//   --labels: the simulator's labels (boxes and orientation, as the paper used corrected
//             detections) and its exact luma frames; the same features the models were trained on.
//   --box:    the operator's first box; the subject is then tracked by median flow and its
//             orientation estimated from its travel (demo_subject_orientation.hpp).
// Each segment's initial action (the demo camera's action where it starts) and the subject's
// orientation come from the labels, or are estimated from the video (always for a video;
// --demo-motion estimated for labels).

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "film/style/segmenter.hpp"
#include "tools/common/command.hpp"
#include "tools/imitfilm/demo_reading_options.hpp"
#include "tools/imitation/style_extract.hpp"

namespace {

using namespace imitfilm;
using cli::fail;

constexpr cli::OptionSpec kOptions[] = {
    {"video", cli::OptionKind::kValue,
     "the demo video (any format OpenCV reads, at least 4 fps; taken at 4 fps, its centre 4:3 part scaled to 640x480; with --labels it may be omitted)"},
    {"box", cli::OptionKind::kValue,
     "the subject's box in the first frame: x,y,w,h (top-left, in the video's pixels; at least 1.5 px each way once scaled to 640x480)"},
    {"detections", cli::OptionKind::kValue,
     "with --video: the subject's boxes from a detector, one per line: time_s,x,y,w,h (video pixels); may give the first box"},
    {"labels", cli::OptionKind::kValue, "the simulator's labels file of the demo (boxes, orientation, exact frames)"},
    {"out", cli::OptionKind::kValue, "write the style file here (FILE.style)"},
    {"paper-rule", cli::OptionKind::kFlag, "segment by the paper's running 0.6 drop rule instead of the best segmentation"},
    {"demo-motion", cli::OptionKind::kValue,
     "with --labels: the camera's motion (each segment's initial action) and the subject's orientation from the labels (default) or estimated from the video as for a plain video: labels|estimated"},
    tools::kModelsOption,
    tools::kCutPenaltyOption,
    tools::kLeastPOption,
};
constexpr std::size_t kNumOptions = sizeof kOptions / sizeof kOptions[0];

int run(int argc, char** argv) {
  const char* cmd = "imitfilm style";
  cli::Args args;
  if (!args.parse(argc, argv, 1, kOptions, kNumOptions)) return fail(cli::kExitUsage, cmd, "%s", args.error());
  if (args.help()) {
    cli::print_help(cmd, "(--video FILE [--box x,y,w,h] [--detections FILE] | --labels FILE [--demo-motion labels|estimated]) [--out FILE.style] [--models DIR] [--cut-penalty X] [--least-p P] [--json]",
                    "Extracts the filming style of a demo video: the per-snippet probability curve of the five\n"
                    "styles, the single-style segments (the best segmentation of the whole demo by the style\n"
                    "network, or with --paper-rule the paper's 0.6 drop rule), and a style file with each\n"
                    "segment's style feature, using the shipped integer networks (or with --models those of a\n"
                    "training run; a style file made with them flies only with them).",
                    kOptions, kNumOptions);
    return cli::kExitOk;
  }
  const char* video = args.value("video");
  const char* labels = args.value("labels");
  const char* box_text = args.value("box");
  const char* detections = args.value("detections");
  if (labels == nullptr && (video == nullptr || (box_text == nullptr && detections == nullptr))) {
    return fail(cli::kExitUsage, cmd, "give --labels FILE, or --video FILE with --box x,y,w,h or --detections FILE (see --help)");
  }
  if (labels != nullptr && detections != nullptr) {
    return fail(cli::kExitUsage, cmd, "--detections goes with --video: the labels already hold every box");
  }
  double box[4] = {0, 0, 0, 0};
  if (labels == nullptr && box_text != nullptr && cli::parse_double_list(box_text, box, 4) != 4) {
    return fail(cli::kExitUsage, cmd, "--box wants x,y,w,h in pixels, got '%s'", box_text);
  }
  imitation::DemoMotion motion = imitation::DemoMotion::kLabels;
  std::string refused;
  if (!tools::read_demo_motion(args, motion, refused)) return fail(cli::kExitUsage, cmd, "%s", refused.c_str());
  if (labels == nullptr) motion = imitation::DemoMotion::kEstimated;  // a video has no labels
  if (!tools::apply_demo_reading_options(args, refused)) return fail(cli::kExitUsage, cmd, "%s", refused.c_str());
  imitation::StyleExtraction ex;
  try {
    const auto segmenter = args.has("paper-rule") ? imitation::Segmenter::kPaperRule : imitation::Segmenter::kChangePoints;
    ex = labels != nullptr ? imitation::extract_style_from_labels(labels, segmenter, motion)
                           : imitation::extract_style_from_video_and_detections(imitation::read_demo_video(video),
                                                                                box_text != nullptr ? box : nullptr, detections, segmenter);
  } catch (const std::exception& e) {
    // A file that cannot be read is an I/O problem; anything else is bad input.
    const bool io = std::strncmp(e.what(), "cannot read", 11) == 0;
    return fail(io ? cli::kExitIo : cli::kExitUsage, cmd, "%s", e.what());
  }
  const film::StyleFile& sf = ex.file;
  const std::size_t n_snippets = ex.snippets;
  const char* out_path = args.value("out");
  if (out_path != nullptr) {
    try {
      imitation::write_style_file(sf, out_path);
    } catch (const std::exception& e) {
      return fail(cli::kExitIo, cmd, "%s", e.what());
    }
  }
  if (args.json()) {
    cli::JsonWriter w(stdout, true);
    w.begin_object();
    w.field("frames", ex.frames);
    w.field("fps", ex.fps);
    w.field("snippets", n_snippets);
    w.key("styles").begin_array();
    for (int c = 0; c < 5; ++c) w.value(film::to_string(static_cast<film::Style>(c)));
    w.end_array();
    w.key("curve").begin_array();
    for (std::size_t k = 0; k < n_snippets; ++k) {
      w.begin_object();
      w.field("t_s", ex.curve_t_s[k]);
      w.key("p").begin_array();
      for (float p : ex.curve[k]) w.value(static_cast<double>(p));
      w.end_array();
      w.end_object();
    }
    w.end_array();
    w.key("segments").begin_array();
    for (std::size_t i = 0; i < sf.n_segments; ++i) {
      const film::StyleSegment& s = sf.segments[i];
      w.begin_object();
      w.field("style", film::to_string(static_cast<film::Style>(s.style)));
      w.field("start_s", static_cast<double>(s.start_s));
      w.field("duration_s", static_cast<double>(s.duration_s));
      w.field("probability", static_cast<double>(s.probability[s.style]));
      if (s.has_initial_action) {
        w.key("initial_action").begin_array();
        for (float a : s.initial_action) w.value(static_cast<double>(a));
        w.end_array();
      }
      w.end_object();
    }
    w.end_array();
    w.field("demo_motion", imitation::to_string(motion));
    w.field("models", imitation::models_in_use().dir.empty() ? "shipped" : imitation::models_in_use().dir.c_str());
    w.field("cut_penalty", imitation::segmentation_in_use().cut_penalty);
    w.field("least_p", imitation::segmentation_in_use().min_probability);
    if (ex.source_width > 0) {  // what was read from the video, before it was taken to 4 fps and 640x480
      w.key("video").begin_object();
      w.field("fps", ex.source_fps);
      w.field("width", ex.source_width);
      w.field("height", ex.source_height);
      w.field("frames", ex.source_frames);
      if (ex.detections_used >= 0) w.field("frames_with_detections", ex.detections_used);
      w.end_object();
    }
    if (out_path != nullptr) w.field("style_file", out_path);
    w.end_object();
    w.finish();
  } else {
    if (ex.source_width > 0 && (ex.source_width != 640 || ex.source_height != 480 || ex.source_frames != ex.frames)) {
      std::printf("video: %d frames at %g fps, %dx%d; read at 4 fps, its centre 4:3 part scaled to 640x480\n", ex.source_frames,
                  ex.source_fps > 0 ? ex.source_fps : 4.0, ex.source_width, ex.source_height);
    }
    if (ex.detections_used >= 0) std::printf("detections: on %d of the %d frames\n", ex.detections_used, ex.frames);
    std::printf("%d frames, %zu snippets, %zu segment(s)%s%s:\n", ex.frames, n_snippets, sf.n_segments,
                imitation::models_in_use().dir.empty() ? "" : ", read with ", imitation::models_in_use().dir.empty() ? "" : imitation::models_description().c_str());
    for (std::size_t i = 0; i < sf.n_segments; ++i) {
      const film::StyleSegment& s = sf.segments[i];
      std::printf("  %6.2f s  +%6.2f s  %-12s p=%.3f\n", static_cast<double>(s.start_s), static_cast<double>(s.duration_s),
                  film::to_string(static_cast<film::Style>(s.style)), static_cast<double>(s.probability[s.style]));
    }
    if (out_path != nullptr) std::printf("style file: %s\n", out_path);
  }
  return cli::kExitOk;
}

}  // namespace

IMITFILM_COMMAND("style", "extract the filming style of a demo video (curve, segments, style file)", run);
