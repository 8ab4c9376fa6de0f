// imitfilm closed-loop [--scenes N] [--styles LIST] [--mixed N] [--seed-offset K] [--out DIR] [--no-baseline] [--demo-motion labels|estimated] [--demo-input labels|video|video+detector] [--models DIR] [--cut-penalty X] [--least-p P] [--json]
//
// The closed-loop evaluation of issue 8, reported like the paper's Tables 4 and 5: for each style,
// N demos (new seeds) each imitated in a new scene; the fraction of flights whose captured footage
// the style network classifies as the demo's style, and the fraction that the simulator's geometric
// style tests pass on the flown trajectory (an independent judge); then mixed demos: where the demo
// segmentation (tools/imitation/demo_segmentation.hpp) cut the demo against its true boundaries, and
// the captured style of each true segment, beside the scratch baseline of Table 5 (Huang et al.
// 2019: the same demo, the same scene, flown with action networks trained from scratch on each demo
// segment alone; models/trainer/scratch.hpp). The baseline needs the trainer (libtorch); a build without it reports
// the baseline as unavailable. With --demo-input video each demo is read as a plain video would be:
// rendered to MJPG and read from its frames and the subject's first box alone (the tracker, and the
// camera motion and orientation estimated), as `imitfilm imitate --demo VIDEO --box B` reads one.

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/features/extract.hpp"
#include "sim/dataset/clip.hpp"
#include "sim/dataset/clip_writer.hpp"
#include "sim/closed_loop/sim_detector.hpp"
#include "sim/groundtruth/labels_io.hpp"
#include "tools/common/command.hpp"
#include "tools/imitfilm/demo_reading_options.hpp"
#include "tools/imitation/demo_camera_motion.hpp"
#include "tools/imitation/demo_subject_orientation.hpp"
#include "tools/imitation/flight_diagnosis.hpp"
#include "tools/imitation/imitation_job.hpp"
#include "tools/imitfilm/apps.hpp"
#if defined(IMITFILM_HAVE_TRAINER)
#include "models/trainer/scratch.hpp"
#endif

namespace {

using namespace imitfilm;
using cli::fail;

constexpr cli::OptionSpec kOptions[] = {
    {"scenes", cli::OptionKind::kValue, "demos (each in a new scene) per style (default 10)"},
    {"styles", cli::OptionKind::kValue, "comma-separated styles (default: all five)"},
    {"mixed", cli::OptionKind::kValue, "mixed demos of 2-3 segments (default 5)"},
    {"out", cli::OptionKind::kValue, "folder for the demos, logs and the report (default imitfilm-closed-loop)"},
    {"duration", cli::OptionKind::kValue, "single-style demo length in seconds (default 20)"},
    {"framing-gain", cli::OptionKind::kValue, "the flights' framing assist gain, 0..1 (default 0.5)"},
    {"seed-offset", cli::OptionKind::kValue,
     "added to every demo and scene seed (default 0: demos 100+k, scenes 1000+k; mixed 500+k, 2000+k), to check a change on flights it was not chosen on"},
    {"no-baseline", cli::OptionKind::kFlag, "skip the scratch baseline (Huang et al. 2019) of the mixed demos"},
    {"baseline-single", cli::OptionKind::kFlag, "also fly the scratch baseline for the single-style demos"},
    {"baseline-steps", cli::OptionKind::kValue, "the scratch baseline's training steps per segment (default 300)"},
    {"demo-motion", cli::OptionKind::kValue,
     "the demo camera's motion (each segment's initial action) and the subject's orientation from the demo's labels (default) or estimated from its video as for a plain video: labels|estimated"},
    {"demo-input", cli::OptionKind::kValue,
     "what each demo is read from: its labels and exact frames (default: the boxes the models were trained on), or its rendered MJPG video and first box as a plain video (the subject tracked, camera motion and orientation estimated), or that with the simulated detector's boxes once a second (DIR/*/demo.detections): labels|video|video+detector"},
    tools::kModelsOption,
    tools::kCutPenaltyOption,
    tools::kLeastPOption,
};
constexpr std::size_t kNumOptions = sizeof kOptions / sizeof kOptions[0];

// The scratch baseline of one demo: per segment a network trained from scratch on it alone.
struct BaselineRow {
  bool flown = false;
  std::vector<imitation::SegmentVerdict> segments;
  bool classified = false, geometric = false;
  std::vector<double> train_s;                      // per segment: training + quantisation wall time
  std::vector<int> tuples;                          // per segment
  std::vector<double> initial_loss, final_loss;     // per segment
  std::string safety;
  std::string error;
};

struct FlightRow {
  std::string demo_style;
  std::uint64_t demo_seed = 0, scene_seed = 0;
  std::vector<imitation::SegmentVerdict> segments;
  std::vector<double> true_cuts_s, found_cuts_s;
  // The demo's true segments (their middles and styles) and where each demo segment read starts:
  // a mixed demo's segments are judged over the true ones, so a segment the extraction missed counts.
  std::vector<double> true_mids_s, read_starts_s;
  std::vector<int> true_styles;
  bool demo_classified = false;  // the demo's own segments have the labelled styles
  bool classified = false, geometric = false;
  std::string safety;
  double wall_s = 0.0;
  std::string error;
  BaselineRow baseline;
};

constexpr double kDemoFps = 4.0;  // the simulator's clips (DESIGN.md section 10)

// A single-style flight is classified right when every segment it flew (more than one where the
// demo was cut) is captured as the demo's true style.
bool captured_all_as(const std::vector<imitation::SegmentVerdict>& segments, int style) {
  if (segments.empty()) return false;
  for (const auto& s : segments) {
    if (s.captured_style != style) return false;
  }
  return true;
}

// Why a single-style flight failed (flight_diagnosis.hpp); nothing for a mixed demo's flight or one
// that did not fly.
std::optional<imitation::FlightDiagnosis> diagnosis_of(const std::string& demo_style, const std::vector<imitation::SegmentVerdict>& segs) {
  const auto label = sim::parse_style(demo_style);
  if (!label || segs.empty()) return std::nullopt;
  return imitation::diagnose_single_style_flight(static_cast<int>(*label), segs);
}

// The flown segment that imitates true segment j of a mixed demo (the one flying the demo's
// segment that holds j's middle): how the closed loop judges j. nullptr where there is none.
const imitation::SegmentVerdict* flown_for(const FlightRow& r, const std::vector<imitation::SegmentVerdict>& segs, std::size_t j) {
  std::size_t i = 0;
  while (i + 1 < r.read_starts_s.size() && r.read_starts_s[i + 1] <= r.true_mids_s[j]) ++i;
  return i < segs.size() ? &segs[i] : nullptr;
}

bool make_dir(const std::string& p) { return mkdir(p.c_str(), 0755) == 0 || errno == EEXIST; }
const char* style_text(int s) { return film::to_string(static_cast<film::Style>(s)); }

// "    proposed: fly-by -> fly-by, orbiting -> follow" (demo segment style -> captured style).
void print_segments(std::FILE* f, const char* who, const std::vector<imitation::SegmentVerdict>& segs) {
  std::fprintf(f, "    %-9s", who);
  for (std::size_t i = 0; i < segs.size(); ++i) {
    std::fprintf(f, "%s%s -> %s", i == 0 ? " " : ", ", style_text(segs[i].demo_style),
                 segs[i].captured_style >= 0 ? style_text(segs[i].captured_style) : "none");
  }
  std::fprintf(f, "\n");
}

// Trains one scratch network per segment of the demo's style file and flies them in the same
// scene as the proposed model (its files in DIR/baseline). Any failure is the baseline's error only.
void fly_baseline(const imitation::DemoInput& demo, const std::string& dir, const imitation::JobOptions& proposed,
                  int steps, imitation::DemoMotion motion, BaselineRow& b) {
#if defined(IMITFILM_HAVE_TRAINER)
  namespace tr = models::trainer;
  try {
    // The float models of the set in use (tools/imitation/model_set.hpp): their encoders and style
    // network, which the scratch networks pair with.
    static std::unique_ptr<models::nets::FloatModels> shipped;
    static std::uint64_t shipped_digest = 0;
    static std::string load_error;
    static std::string loaded_path = "(none)";
    const std::string float_path = imitation::float_models_path();
    if (float_path != loaded_path) {  // the first demo, or another choice of models
      shipped.reset();
      load_error.clear();
      loaded_path = float_path;
    }
    if (!shipped && load_error.empty()) {
      shipped = float_path.empty() ? tr::load_shipped_float_models(shipped_digest, load_error)
                                   : tr::load_float_models(float_path, shipped_digest, load_error);
    }
    if (!shipped) throw std::runtime_error(load_error);
    const film::StyleFile& sf = demo.style.file;
    if (shipped_digest != imitation::models_data_digest()) {
      throw std::runtime_error("the float models of " + imitation::models_description() +
                               " were trained on other data than its quantised ones (digest differs)");
    }
    // The demo's training features (the same extraction as the dataset's: exact frames, ground-truth
    // boxes, the labels' camera actions and orientation, or with --demo-motion estimated those
    // estimated from the video, as the proposed flight's are).
    models::features::ClipFeatures clip = models::features::extract_clip(dir + "/demo.json");
    if (motion == imitation::DemoMotion::kEstimated) {
      const imitation::DemoCameraMotion m = imitation::estimate_demo_camera_motion(clip.fg, clip.bg, clip.frames);
      clip.action = m.action;
      imitation::apply_estimated_orientation(clip.fg, m, clip.frames, kDemoFps);
    }
    const std::string bdir = dir + "/baseline";
    make_dir(bdir);
    std::vector<std::vector<std::uint8_t>> blobs;
    tr::ScratchConfig cfg;
    cfg.steps = steps;
    for (std::size_t i = 0; i < sf.n_segments; ++i) {
      // Segment i holds snippets [s0, s1): its start_s is a snippet start, one every kSnippetStride
      // frames of the 4 fps demo.
      const auto snippet_at = [](float start_s) {
        return static_cast<int>(std::lround(start_s * kDemoFps / static_cast<double>(models::features::kSnippetStride)));
      };
      const int s0 = snippet_at(sf.segments[i].start_s);
      const int s1 = i + 1 < sf.n_segments ? snippet_at(sf.segments[i + 1].start_s) : clip.snippets();
      cfg.seed = 1 + i;  // fixed: the same demo gets the same networks
      tr::ScratchResult r = tr::train_scratch_segment(*shipped, sf.model_digest, clip, s0, s1, cfg);
      b.tuples.push_back(r.tuples);
      if (!r.ok) throw std::runtime_error("segment " + std::to_string(i) + ": " + r.error);
      b.train_s.push_back(r.train_s + r.quantize_s);
      b.initial_loss.push_back(r.initial_loss);
      b.final_loss.push_back(r.final_loss);
      const std::string blob_path = bdir + "/scratch_segment" + std::to_string(i) + ".imfb";
      std::FILE* f = std::fopen(blob_path.c_str(), "wb");
      bool written = f != nullptr && std::fwrite(r.blob.data(), 1, r.blob.size(), f) == r.blob.size();
      if (f != nullptr) written = std::fclose(f) == 0 && written;
      if (!written) throw std::runtime_error("cannot write " + blob_path + ": " + std::strerror(errno) + " (disk full?)");
      blobs.push_back(std::move(r.blob));
    }
    imitation::JobOptions o = proposed;
    o.out_dir = bdir;
    o.action_override = std::move(blobs);
    o.action_label = "scratch baseline (Huang et al. 2019: trained from scratch on each demo segment alone)";
    const imitation::JobResult r = imitation::run_imitation(
        demo, imitation::style_file_bytes(sf), o, "closed loop, scratch baseline: " + demo.description);
    b.flown = true;
    b.segments = r.verdict.segments;
    b.classified = r.verdict.classified_ok;
    b.geometric = r.verdict.geometric_ok;
    b.safety = film::to_string(r.flight.final_state);
    if (!r.replay_identical) b.error = "replay differs";
  } catch (const std::exception& e) {
    b.error = e.what();
  }
#else
  (void)demo;
  (void)dir;
  (void)proposed;
  (void)steps;
  (void)motion;
  b.error = "this build has no trainer (IMITFILM_TRAINER off): no scratch baseline";
#endif
}

// The simulated detector's boxes for the demo (sim/closed_loop/sim_detector.hpp: the labels' box
// with its noise, seeded by the demo's seed), once a second, written as DIR/demo.detections in the
// format of tools/imitation/demo_detections.hpp: what a person detector run over the footage gives.
std::string write_demo_detections(const std::string& dir, const sim::ClipLabels& labels, std::uint64_t seed) {
  sim::DetectorConfig c;
  c.seed = seed;
  sim::SimDetector detector(c);
  const std::string path = dir + "/demo.detections";
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  std::fprintf(f, "# time_s,x,y,w,h: the simulated detector once a second (imitfilm closed-loop --demo-input video+detector)\n");
  for (std::size_t i = 0; i < labels.frames.size(); ++i) {
    const sim::Detection d = detector.detect(labels.frames[i]);  // every frame: the same random stream
    if (i % 4 != 0 || !d.found) continue;
    std::fprintf(f, "%.3f,%.3f,%.3f,%.3f,%.3f\n", static_cast<double>(i) / 4.0, d.cx_px - d.w_px / 2, d.cy_px - d.h_px / 2, d.w_px,
                 d.h_px);
  }
  if (std::fclose(f) != 0) throw std::runtime_error("cannot write '" + path + "'");
  return path;
}

// Reads the demo as a plain video: its MJPG frames and the subject's box in its first frame, from
// the labels (what an operator would draw); with `detector`, also the simulated detector's boxes.
imitation::DemoInput load_demo_video(const std::string& dir, bool detector, std::uint64_t seed) {
  const sim::ClipLabels labels = sim::read_labels(dir + "/demo.json");
  if (labels.frames.empty() || !labels.frames[0].visible) {
    throw std::runtime_error("the demo's first frame does not show the subject: no first box to read the video from");
  }
  const sim::FrameTruth& f = labels.frames[0];
  const double box[4] = {f.box_x, f.box_y, f.box_w, f.box_h};
  if (!imitation::demo_box_fits(box)) throw std::runtime_error("the demo's first box is too small to track from");
  if (!detector) return imitation::load_demo(dir + "/demo.avi", box, imitation::DemoMotion::kEstimated);
  const std::string detections = write_demo_detections(dir, labels, seed);
  return imitation::load_demo(dir + "/demo.avi", box, imitation::DemoMotion::kEstimated, detections.c_str());
}

FlightRow fly_one(const std::optional<sim::Style>& style, std::uint64_t demo_seed, std::uint64_t scene_seed, double duration,
                  const std::string& dir, double framing_gain, int baseline_steps, imitation::DemoMotion motion,
                  bool from_video, bool with_detector) {
  FlightRow row;
  row.demo_style = style ? sim::to_string(*style) : "mixed";
  row.demo_seed = demo_seed;
  row.scene_seed = scene_seed;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    make_dir(dir);
    sim::ClipSpec spec;
    spec.style = style;
    spec.seed = demo_seed;
    spec.duration_s = duration;
    sim::Clip clip(spec);
    sim::ClipWriteOptions wopt;
    wopt.luma = sim::LumaFormat::kY8;  // the exact frames: the scratch baseline's training features
    wopt.write_video = from_video;
    sim::write_clip(clip, dir + "/demo.avi", wopt);
    std::vector<int> true_styles;
    const auto& segs = clip.trajectory().segments();
    for (std::size_t i = 0; i < segs.size(); ++i) {
      true_styles.push_back(static_cast<int>(segs[i].style));
      row.true_mids_s.push_back(0.5 * (segs[i].start_s + segs[i].end_s));
      if (i > 0) row.true_cuts_s.push_back(segs[i].start_s);
    }
    row.true_styles = true_styles;
    imitation::DemoInput demo =
        from_video ? load_demo_video(dir, with_detector, demo_seed) : imitation::load_demo(dir + "/demo.json", nullptr, motion);
    demo.description = row.demo_style + " demo, seed " + std::to_string(demo_seed);
    row.found_cuts_s = demo.style.cut_t_s;
    row.demo_classified = demo.style.file.n_segments == true_styles.size();
    for (std::size_t i = 0; row.demo_classified && i < true_styles.size(); ++i) {
      row.demo_classified = demo.style.file.segments[i].style == true_styles[i];
    }
    imitation::JobOptions o;
    o.out_dir = dir;
    o.scene_seed = scene_seed;
    o.framing_gain = framing_gain;
    // The judge tests each flown segment against the demo's true style at the middle of the demo
    // segment it imitates (a single-style demo cut in two is judged as that one style twice).
    for (std::size_t i = 0; i < demo.style.file.n_segments; ++i) {
      const film::StyleSegment& ds = demo.style.file.segments[i];
      o.label_styles.push_back(static_cast<int>(clip.trajectory().style_at(ds.start_s + 0.5 * ds.duration_s)));
      row.read_starts_s.push_back(ds.start_s);
    }
    const imitation::JobResult r = imitation::run_imitation(
        demo, imitation::style_file_bytes(demo.style.file), o, "closed loop: " + demo.description);
    row.segments = r.verdict.segments;
    row.classified = r.verdict.classified_ok;
    row.geometric = r.verdict.geometric_ok;
    row.safety = film::to_string(r.flight.final_state);
    if (!r.replay_identical) row.error = "replay differs";
    if (baseline_steps > 0) fly_baseline(demo, dir, o, baseline_steps, motion, row.baseline);
  } catch (const std::exception& e) {
    row.error = e.what();
  }
  row.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return row;
}

int run(int argc, char** argv) {
  const char* cmd = "imitfilm closed-loop";
  cli::Args args;
  if (!args.parse(argc, argv, 1, kOptions, kNumOptions)) return fail(cli::kExitUsage, cmd, "%s", args.error());
  if (args.help()) {
    cli::print_help(cmd, "[--scenes N] [--styles LIST] [--mixed N] [--seed-offset K] [--out DIR] [--no-baseline] [--baseline-single] [--demo-motion labels|estimated] [--demo-input labels|video|video+detector] [--models DIR] [--cut-penalty X] [--least-p P] [--json]",
                    "Closed-loop evaluation (paper Tables 4 and 5): per style, N demos imitated in new scenes,\n"
                    "judged by the style network and by the simulator's geometric style tests; then mixed demos,\n"
                    "each also flown by the scratch baseline (Huang et al. 2019: action networks trained from\n"
                    "scratch on each demo segment alone; files in DIR/mixed_K/baseline).",
                    kOptions, kNumOptions);
    return cli::kExitOk;
  }
  long long scenes = 10, mixed = 5;
  if (!args.get_int("scenes", scenes) || !args.get_int("mixed", mixed) || scenes < 0 || mixed < 0 || scenes > 1000) {
    return fail(cli::kExitUsage, cmd, "--scenes and --mixed want counts >= 0");
  }
  long long seed_offset = 0;
  if (!args.get_int("seed-offset", seed_offset) || seed_offset < 0 || seed_offset > 1000000) {
    return fail(cli::kExitUsage, cmd, "--seed-offset wants a number in 0..1000000");
  }
  const auto off = static_cast<std::uint64_t>(seed_offset);
  double duration = 20.0;
  if (args.has("duration")) {
    double d[1];
    if (cli::parse_double_list(args.value("duration"), d, 1) != 1 || !(d[0] >= 4.0 && d[0] <= 60.0)) {
      return fail(cli::kExitUsage, cmd, "--duration wants seconds in 4..60");
    }
    duration = d[0];
  }
  double gain = 0.5;
  if (args.has("framing-gain")) {
    double g[1];
    if (cli::parse_double_list(args.value("framing-gain"), g, 1) != 1 || !(g[0] >= 0.0 && g[0] <= 1.0)) {
      return fail(cli::kExitUsage, cmd, "--framing-gain wants a number in 0..1");
    }
    gain = g[0];
  }
  long long baseline_steps = 300;
  if (!args.get_int("baseline-steps", baseline_steps) || baseline_steps < 1 || baseline_steps > 100000) {
    return fail(cli::kExitUsage, cmd, "--baseline-steps wants a count in 1..100000");
  }
  const int mixed_steps = args.has("no-baseline") ? 0 : static_cast<int>(baseline_steps);
  const int single_steps = args.has("baseline-single") ? mixed_steps : 0;
  imitation::DemoMotion motion = imitation::DemoMotion::kLabels;
  std::string refused;
  if (!tools::read_demo_motion(args, motion, refused)) return fail(cli::kExitUsage, cmd, "%s", refused.c_str());
  const std::string demo_input = args.value_or("demo-input", "labels");
  if (demo_input != "labels" && demo_input != "video" && demo_input != "video+detector") {
    return fail(cli::kExitUsage, cmd, "--demo-input wants labels, video or video+detector, got '%s'", demo_input.c_str());
  }
  const bool from_video = demo_input != "labels";
  const bool with_detector = demo_input == "video+detector";
  if (from_video && motion == imitation::DemoMotion::kLabels && args.has("demo-motion")) {
    return fail(cli::kExitUsage, cmd, "--demo-input video estimates the demo's motion: --demo-motion labels does not apply");
  }
  if (from_video) motion = imitation::DemoMotion::kEstimated;  // all a video has (also the baseline's)
  if (!tools::apply_demo_reading_options(args, refused)) return fail(cli::kExitUsage, cmd, "%s", refused.c_str());
  std::vector<sim::Style> styles;
  const std::string list = args.value_or("styles", "fly-by,fly-through,follow,orbiting,super-dolly");
  for (std::size_t p = 0; p <= list.size();) {
    const std::size_t q = list.find(',', p);
    const std::string name = list.substr(p, q == std::string::npos ? std::string::npos : q - p);
    const auto s = sim::parse_style(name);
    if (!s) return fail(cli::kExitUsage, cmd, "unknown style '%s' in --styles", name.c_str());
    styles.push_back(*s);
    if (q == std::string::npos) break;
    p = q + 1;
  }
  const std::string out = args.value_or("out", "imitfilm-closed-loop");
  if (!make_dir(out)) return fail(cli::kExitIo, cmd, "cannot create '%s': %s", out.c_str(), std::strerror(errno));
  tools::register_apps();

  std::vector<FlightRow> rows;
  const auto t0 = std::chrono::steady_clock::now();
  for (const sim::Style st : styles) {
    for (long long k = 0; k < scenes; ++k) {
      const std::uint64_t demo_seed = off + 100 + static_cast<std::uint64_t>(k), scene_seed = off + 1000 + static_cast<std::uint64_t>(k);
      const std::string dir = out + "/" + sim::to_string(st) + "_" + std::to_string(k);
      rows.push_back(fly_one(st, demo_seed, scene_seed, duration, dir, gain, single_steps, motion, from_video, with_detector));
      const FlightRow& r = rows.back();
      if (!args.json()) {
        std::fprintf(stderr, "  %-12s demo %3llu scene %4llu: %s, geometric %s%s%s (%.1f s)\n", r.demo_style.c_str(),
                     static_cast<unsigned long long>(demo_seed), static_cast<unsigned long long>(scene_seed),
                     r.segments.empty() || r.segments[0].captured_style < 0 ? "none" : style_text(r.segments[0].captured_style),
                     r.geometric ? "pass" : "fail", r.error.empty() ? "" : ": ", r.error.c_str(), r.wall_s);
        const auto why = diagnosis_of(r.demo_style, r.segments);
        if (why && why->cause != imitation::FailureCause::kNone) {
          std::fprintf(stderr,
                       "    why: %s (read as %s; captured as %s; geometric: %s; subject hidden by the scene in %.0f %% of the "
                       "frames, in view and lost by the tracker in %.0f %%)\n",
                       imitation::to_string(why->cause), why->read_as.c_str(), why->captured_as.c_str(),
                       why->geometric_failed.empty() ? "passed" : why->geometric_failed.c_str(), 100.0 * why->hidden_by_scene,
                       100.0 * why->lost_in_view);
        }
        if (single_steps > 0) {
          print_segments(stderr, "baseline", r.baseline.segments);
          if (!r.baseline.error.empty()) std::fprintf(stderr, "    baseline: %s\n", r.baseline.error.c_str());
        }
      }
    }
  }
  for (long long k = 0; k < mixed; ++k) {
    const std::uint64_t demo_seed = off + 500 + static_cast<std::uint64_t>(k), scene_seed = off + 2000 + static_cast<std::uint64_t>(k);
    rows.push_back(fly_one(std::nullopt, demo_seed, scene_seed, 36.0, out + "/mixed_" + std::to_string(k), gain, mixed_steps, motion,
                           from_video, with_detector));
    const FlightRow& r = rows.back();
    if (!args.json()) {
      std::fprintf(stderr, "  mixed        demo %3llu scene %4llu: %zu segments%s%s (%.1f s)\n",
                   static_cast<unsigned long long>(demo_seed), static_cast<unsigned long long>(scene_seed),
                   r.segments.size(), r.error.empty() ? "" : ": ", r.error.c_str(), r.wall_s);
      print_segments(stderr, "proposed", r.segments);
      if (mixed_steps > 0) {
        print_segments(stderr, "baseline", r.baseline.segments);
        if (!r.baseline.error.empty()) std::fprintf(stderr, "    baseline: %s\n", r.baseline.error.c_str());
      }
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Table 4: per style.
  struct Agg {
    int n = 0, classified = 0, geometric = 0, demo_ok = 0;
    double live = 0;
    int bn = 0, bclassified = 0, bgeometric = 0;  // the scratch baseline (--baseline-single)
  };
  std::vector<Agg> agg(5);
  for (const FlightRow& r : rows) {
    if (r.demo_style == "mixed" || r.segments.empty()) continue;
    Agg& a = agg[static_cast<std::size_t>(r.segments[0].demo_style)];
    // Judged against the demo's own label: a demo the network misread counts as a failed flight.
    const auto label = sim::parse_style(r.demo_style);
    const int want = label ? static_cast<int>(*label) : -1;
    Agg& b = agg[static_cast<std::size_t>(want)];
    (void)a;
    ++b.n;
    b.demo_ok += r.demo_classified ? 1 : 0;
    b.classified += captured_all_as(r.segments, want) ? 1 : 0;
    b.geometric += r.geometric ? 1 : 0;
    b.live += r.segments[0].live_agreement;
    if (r.baseline.flown && !r.baseline.segments.empty()) {
      ++b.bn;
      b.bclassified += captured_all_as(r.baseline.segments, want) ? 1 : 0;
      b.bgeometric += r.baseline.geometric ? 1 : 0;
    }
  }
  // Table 5: mixed.
  int seg_total = 0, seg_right = 0, cuts_total = 0, cuts_within_1s = 0;
  int base_demos = 0, base_missing = 0, base_total = 0, base_right = 0;  // the scratch baseline
  for (const FlightRow& r : rows) {
    if (r.demo_style != "mixed") continue;
    for (double tc : r.true_cuts_s) {
      ++cuts_total;
      double best = 1e9;
      for (double fc : r.found_cuts_s) best = std::min(best, std::fabs(fc - tc));
      cuts_within_1s += best <= 1.0 ? 1 : 0;
    }
    // Right, per true segment of the demo: the flown segment that imitates the demo at the true
    // segment's middle is captured as the true segment's style. A true segment the extraction
    // merged into its neighbour is then judged by the neighbour's flight (and is wrong unless that
    // footage still reads as its style).
    const auto right = [&r](const std::vector<imitation::SegmentVerdict>& segs, std::size_t j) {
      const imitation::SegmentVerdict* flown = flown_for(r, segs, j);
      return flown != nullptr && flown->captured_style == r.true_styles[j];
    };
    for (std::size_t j = 0; j < r.true_styles.size(); ++j) {
      ++seg_total;
      seg_right += right(r.segments, j) ? 1 : 0;
    }
    if (!r.baseline.flown) {
      base_missing += mixed_steps > 0 ? 1 : 0;
      continue;
    }
    ++base_demos;
    for (std::size_t j = 0; j < r.true_styles.size(); ++j) {
      ++base_total;
      base_right += right(r.baseline.segments, j) ? 1 : 0;
    }
  }
  // Training time of the scratch networks (every flown baseline, mixed and single).
  double train_sum = 0.0, train_max = 0.0;
  int train_n = 0;
  for (const FlightRow& r : rows) {
    for (double t : r.baseline.train_s) {
      train_sum += t;
      train_max = std::max(train_max, t);
      ++train_n;
    }
  }
  const double train_mean = train_n > 0 ? train_sum / train_n : 0.0;

  const std::string md_path = out + "/closed_loop.md";
  if (std::FILE* md = std::fopen(md_path.c_str(), "w")) {
    std::fprintf(md, "# Closed-loop imitation (imitfilm closed-loop)\n\n%lld demos per style, each imitated in a new scene; %.0f s wall.\n"
                 "The demo camera's motion (each segment's initial action) and the subject's orientation: %s.\n"
                 "The demo read from: %s.\nModels (reading, flying and judging): %s; demos cut with penalty %g, least p %g.\n\n",
                 scenes, wall,
                 motion == imitation::DemoMotion::kLabels ? "the labels' truth" : "estimated from the demo video",
                 with_detector ? "its MJPG video, the subject's first box and the simulated detector's boxes once a second (tracked between them)"
                 : from_video  ? "its MJPG video and the subject's first box (tracked)"
                               : "its labels' boxes and exact frames",
                 imitation::models_description().c_str(), imitation::segmentation_in_use().cut_penalty,
                 imitation::segmentation_in_use().min_probability);
    std::fprintf(md, "| style | flights | demo classified | footage classified as the demo's style | geometric judge passes | live self-check agreement |\n|---|---|---|---|---|---|\n");
    for (const sim::Style st : styles) {
      const Agg& a = agg[static_cast<std::size_t>(st)];
      if (a.n == 0) continue;
      std::fprintf(md, "| %s | %d | %.2f | %.2f | %.2f | %.2f |\n", sim::to_string(st), a.n, double(a.demo_ok) / a.n,
                   double(a.classified) / a.n, double(a.geometric) / a.n, a.live / a.n);
    }
    // Why each failed flight failed (flight_diagnosis.hpp): the reading, the scene, the tracker or the flight.
    int failed = 0, by_cause[static_cast<int>(imitation::FailureCause::kFlight) + 1] = {};
    for (const FlightRow& r : rows) {
      const auto d = diagnosis_of(r.demo_style, r.segments);
      if (!d || d->cause == imitation::FailureCause::kNone) continue;
      ++failed;
      ++by_cause[static_cast<int>(d->cause)];
    }
    if (failed > 0) {
      std::fprintf(md, "\n### Flights that failed, and why\n\n%d single-style flight(s) failed (their footage read as another style, or the "
                       "geometric judge failed them): %d with the demo misread (the flight imitated "
                       "what was read), %d not reached, %d with the subject hidden by the scene and %d with the subject in view but lost by the "
                       "tracker, each in at least %.0f %% of a segment's judged frames (the demo read right), %d by the flight itself "
                       "(read right, the subject in view and tracked).\n\n"
                       "| demo | demo seed | scene | cause | demo read as | footage captured as | geometric measures failed | subject hidden by the scene | in view, lost by the tracker |\n"
                       "|---|---|---|---|---|---|---|---|---|\n",
                   failed, by_cause[static_cast<int>(imitation::FailureCause::kDemoMisread)],
                   by_cause[static_cast<int>(imitation::FailureCause::kNotReached)],
                   by_cause[static_cast<int>(imitation::FailureCause::kSceneHidSubject)],
                   by_cause[static_cast<int>(imitation::FailureCause::kTrackerLostSubject)], 100.0 * imitation::kLostSubjectFraction,
                   by_cause[static_cast<int>(imitation::FailureCause::kFlight)]);
      for (const FlightRow& r : rows) {
        const auto d = diagnosis_of(r.demo_style, r.segments);
        if (!d || d->cause == imitation::FailureCause::kNone) continue;
        std::fprintf(md, "| %s | %llu | %llu | %s | %s | %s | %s | %.0f %% | %.0f %% |\n", r.demo_style.c_str(),
                     static_cast<unsigned long long>(r.demo_seed), static_cast<unsigned long long>(r.scene_seed),
                     imitation::to_string(d->cause), d->read_as.c_str(), d->captured_as.c_str(),
                     d->geometric_failed.empty() ? "none" : d->geometric_failed.c_str(), 100.0 * d->hidden_by_scene,
                     100.0 * d->lost_in_view);
      }
    }
    if (single_steps > 0) {
      std::fprintf(md, "\nScratch baseline on the single-style demos (Huang et al. 2019: the action network trained from scratch on the demo alone, same demo and scene):\n\n");
      std::fprintf(md, "| style | flights | footage classified as the demo's style | geometric judge passes |\n|---|---|---|---|\n");
      for (const sim::Style st : styles) {
        const Agg& a = agg[static_cast<std::size_t>(st)];
        if (a.bn == 0) continue;
        std::fprintf(md, "| %s | %d | %.2f | %.2f |\n", sim::to_string(st), a.bn, double(a.bclassified) / a.bn,
                     double(a.bgeometric) / a.bn);
      }
    }
    std::fprintf(md, "\nMixed demos: %d of %d true boundaries found within 1 s; %d of %d true segments captured in their style (judged by the flown segment imitating each one's middle).\n",
                 cuts_within_1s, cuts_total, seg_right, seg_total);
    if (seg_right < seg_total) {
      std::fprintf(md, "\n| mixed demo | scene | true segment | its middle (s) | cause | read there as | footage captured as | hidden by the scene | in view, lost by the tracker |\n"
                       "|---|---|---|---|---|---|---|---|---|\n");
      for (const FlightRow& r : rows) {
        if (r.demo_style != "mixed") continue;
        for (std::size_t j = 0; j < r.true_styles.size(); ++j) {
          const imitation::SegmentVerdict* flown = flown_for(r, r.segments, j);
          if (flown != nullptr && flown->captured_style == r.true_styles[j]) continue;
          const imitation::FlightDiagnosis d = imitation::diagnose_mixed_segment(r.true_styles[j], flown);
          std::fprintf(md, "| %llu | %llu | %zu: %s | %.1f | %s | %s | %s | %.0f %% | %.0f %% |\n",
                       static_cast<unsigned long long>(r.demo_seed), static_cast<unsigned long long>(r.scene_seed), j + 1,
                       style_text(r.true_styles[j]), r.true_mids_s[j], imitation::to_string(d.cause), d.read_as.c_str(),
                       d.captured_as.c_str(), 100.0 * d.hidden_by_scene, 100.0 * d.lost_in_view);
        }
      }
    }
    if (mixed > 0 && mixed_steps > 0) {
      std::fprintf(md, "\n## Mixed demos against the scratch baseline (paper Table 5)\n\n"
                       "The baseline flies the same demo in the same scene with, for each demo segment, an action network "
                       "trained from scratch (random init, %d full-batch Adamax steps) on that segment's snippets alone, "
                       "with the shipped encoders and style network and the demo camera's ground-truth actions "
                       "(models/trainer/scratch.hpp).\n\n", mixed_steps);
      std::fprintf(md, "| | segments captured right |\n|---|---|\n| proposed (one-shot) | %d of %d |\n"
                       "| scratch baseline (Huang et al. 2019) | %d of %d |\n\n",
                   seg_right, seg_total, base_right, base_total);
      std::fprintf(md, "Training per segment: %.2f s on average, %.2f s at most (%d segments; training and quantisation, wall).",
                   train_mean, train_max, train_n);
      if (base_missing > 0) std::fprintf(md, " %d demo(s) without a baseline flight (see the per-demo table).", base_missing);
      std::fprintf(md, "\n\n| demo | scene | demo segments (style file) | proposed captured | baseline captured | baseline training s | baseline note |\n|---|---|---|---|---|---|---|\n");
      for (const FlightRow& r : rows) {
        if (r.demo_style != "mixed") continue;
        const auto styles_of = [](const std::vector<imitation::SegmentVerdict>& segs, bool demo) {
          std::string t;
          for (std::size_t i = 0; i < segs.size(); ++i) {
            const int st = demo ? segs[i].demo_style : segs[i].captured_style;
            t += (i ? ", " : "") + std::string(st >= 0 ? style_text(st) : "none");
          }
          return t;
        };
        std::string ts;
        for (std::size_t i = 0; i < r.baseline.train_s.size(); ++i) {
          char b[32];
          std::snprintf(b, sizeof b, "%s%.2f", i ? ", " : "", r.baseline.train_s[i]);
          ts += b;
        }
        std::fprintf(md, "| %llu | %llu | %s | %s | %s | %s | %s |\n", static_cast<unsigned long long>(r.demo_seed),
                     static_cast<unsigned long long>(r.scene_seed), styles_of(r.segments, true).c_str(),
                     styles_of(r.segments, false).c_str(), styles_of(r.baseline.segments, false).c_str(), ts.c_str(),
                     r.baseline.error.c_str());
      }
    }
    std::fclose(md);
  }
  if (args.json()) {
    cli::JsonWriter w(stdout, true);
    w.begin_object();
    w.field("scenes_per_style", scenes);
    w.field("demo_motion", imitation::to_string(motion));
    w.field("demo_input", demo_input.c_str());
    w.field("models", imitation::models_in_use().dir.empty() ? "shipped" : imitation::models_in_use().dir.c_str());
    w.field("cut_penalty", imitation::segmentation_in_use().cut_penalty);
    w.field("least_p", imitation::segmentation_in_use().min_probability);
    w.key("styles").begin_array();
    for (const sim::Style st : styles) {
      const Agg& a = agg[static_cast<std::size_t>(st)];
      w.begin_object();
      w.field("style", sim::to_string(st));
      w.field("flights", a.n);
      w.field("demo_classified", a.n ? double(a.demo_ok) / a.n : 0.0);
      w.field("classified", a.n ? double(a.classified) / a.n : 0.0);
      w.field("geometric", a.n ? double(a.geometric) / a.n : 0.0);
      w.field("live_agreement", a.n ? a.live / a.n : 0.0);
      if (single_steps > 0) {
        w.key("baseline").begin_object();
        w.field("flights", a.bn);
        w.field("classified", a.bn ? double(a.bclassified) / a.bn : 0.0);
        w.field("geometric", a.bn ? double(a.bgeometric) / a.bn : 0.0);
        w.end_object();
      }
      w.end_object();
    }
    w.end_array();
    w.key("mixed").begin_object();
    w.field("demos", mixed);
    w.field("boundaries", cuts_total);
    w.field("boundaries_within_1s", cuts_within_1s);
    w.field("segments", seg_total);
    w.field("segments_right", seg_right);
    w.key("baseline").begin_object();
    w.field("enabled", mixed_steps > 0);
    w.field("steps", static_cast<long long>(mixed_steps));
    w.field("demos_flown", base_demos);
    w.field("segments", base_total);
    w.field("segments_right", base_right);
    w.end_object();
    w.end_object();
    w.key("baseline_training").begin_object();
    w.field("segments", train_n);
    w.field("mean_s", train_mean);
    w.field("max_s", train_max);
    w.end_object();
    w.key("flights").begin_array();
    for (const FlightRow& r : rows) {
      w.begin_object();
      w.field("demo_style", r.demo_style.c_str());
      w.field("demo_seed", r.demo_seed);
      w.field("scene_seed", r.scene_seed);
      w.field("demo_classified", r.demo_classified);
      w.key("segments").begin_array();
      for (const auto& s : r.segments) {
        w.begin_object();
        w.field("demo_style", style_text(s.demo_style));
        w.field("captured_style", s.captured_style >= 0 ? style_text(s.captured_style) : "none");
        w.field("agreement", s.agreement);
        w.field("live_agreement", s.live_agreement);
        w.field("geometric_pass", s.geometric_pass);
        w.field("geometric", s.geometric_summary.c_str());
        w.key("geometric_failed").begin_array();
        for (const std::string& m : s.geometric_failed) w.value(m.c_str());
        w.end_array();
        w.field("hidden_by_scene", s.hidden_by_scene);
        w.field("lost_in_view", s.lost_in_view);
        w.end_object();
      }
      w.end_array();
      if (const auto d = diagnosis_of(r.demo_style, r.segments)) {
        w.key("diagnosis").begin_object();
        w.field("cause", imitation::to_string(d->cause));
        w.field("read_as", d->read_as.c_str());
        w.field("captured_as", d->captured_as.c_str());
        w.field("geometric_failed", d->geometric_failed.c_str());
        w.field("hidden_by_scene", d->hidden_by_scene);
        w.field("lost_in_view", d->lost_in_view);
        w.end_object();
      }
      w.field("safety_final", r.safety.c_str());
      w.field("error", r.error.c_str());
      const BaselineRow& b = r.baseline;
      if (b.flown || !b.error.empty()) {
        w.key("baseline").begin_object();
        w.field("flown", b.flown);
        w.key("segments").begin_array();
        for (std::size_t i = 0; i < b.segments.size(); ++i) {
          const auto& sv = b.segments[i];
          w.begin_object();
          w.field("demo_style", style_text(sv.demo_style));
          w.field("captured_style", sv.captured_style >= 0 ? style_text(sv.captured_style) : "none");
          w.field("agreement", sv.agreement);
          w.field("geometric_pass", sv.geometric_pass);
          if (i < b.train_s.size()) {
            w.field("train_s", b.train_s[i]);
            w.field("tuples", b.tuples[i]);
            w.field("initial_loss", b.initial_loss[i]);
            w.field("final_loss", b.final_loss[i]);
          }
          w.end_object();
        }
        w.end_array();
        w.field("classified", b.classified);
        w.field("geometric", b.geometric);
        w.field("safety_final", b.safety.c_str());
        w.field("error", b.error.c_str());
        w.end_object();
      }
      w.field("wall_s", r.wall_s);
      w.end_object();
    }
    w.end_array();
    w.field("report", md_path.c_str());
    w.field("wall_s", wall);
    w.end_object();
    w.finish();
  } else {
    std::printf("closed loop, %lld demos per style (%.0f s)%s%s:\n", scenes, wall,
                imitation::models_in_use().dir.empty() ? "" : ", ", imitation::models_in_use().dir.empty() ? "" : imitation::models_description().c_str());
    std::printf("  %-12s %7s %9s %11s %10s %6s\n", "style", "flights", "demo ok", "classified", "geometric", "live");
    for (const sim::Style st : styles) {
      const Agg& a = agg[static_cast<std::size_t>(st)];
      if (a.n == 0) continue;
      std::printf("  %-12s %7d %9.2f %11.2f %10.2f %6.2f\n", sim::to_string(st), a.n, double(a.demo_ok) / a.n,
                  double(a.classified) / a.n, double(a.geometric) / a.n, a.live / a.n);
    }
    if (single_steps > 0) {
      std::printf("  scratch baseline (single-style demos):\n");
      for (const sim::Style st : styles) {
        const Agg& a = agg[static_cast<std::size_t>(st)];
        if (a.bn == 0) continue;
        std::printf("  %-12s %7d %9s %11.2f %10.2f\n", sim::to_string(st), a.bn, "", double(a.bclassified) / a.bn,
                    double(a.bgeometric) / a.bn);
      }
    }
    if (mixed > 0) {
      std::printf("  mixed: %d of %d boundaries within 1 s, %d of %d true segments captured right\n", cuts_within_1s, cuts_total,
                  seg_right, seg_total);
      if (mixed_steps > 0) {
        std::printf("  mixed, scratch baseline (Huang et al. 2019): %d of %d true segments captured right (%d of %lld demos flown)\n",
                    base_right, base_total, base_demos, mixed);
      }
    }
    if (train_n > 0) {
      std::printf("  scratch training per segment: %.2f s mean, %.2f s max (%d segments)\n", train_mean, train_max, train_n);
    }
    std::printf("  report: %s\n", md_path.c_str());
  }
  return cli::kExitOk;
}

}  // namespace

IMITFILM_COMMAND("closed-loop", "closed-loop evaluation: imitation flights in new scenes, judged per style (Tables 4, 5)", run);
