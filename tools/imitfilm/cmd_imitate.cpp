// imitfilm imitate (--style-file F | --demo FILE [--box x,y,w,h] [--detections FILE]) --scene-seed N --out DIR [--demo-motion labels|estimated] [--models DIR] [--cut-penalty X] [--least-p P] [--json]
//
// One-shot imitation in simulation (issue 8): the demo's style (from a style file, the simulator's
// labels of a demo, or a demo video with the subject's first box), then the flight core's filming
// app flies the simulated M100 over the DJI link on a pseudo-terminal in a new scene, imitating each
// segment in order. Writes the captured video, the side-by-side video, the flight log and the report;
// the JSON holds the demo's and the captured style per segment. See tools/imitation/README.md.

#include <sys/stat.h>

#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "tools/common/command.hpp"
#include "tools/imitfilm/demo_reading_options.hpp"
#include "tools/imitation/imitation_job.hpp"
#include "tools/imitfilm/apps.hpp"

namespace {

using namespace imitfilm;
using cli::fail;

constexpr cli::OptionSpec kOptions[] = {
    {"style-file", cli::OptionKind::kValue, "a style file made by `imitfilm style --out`"},
    {"demo", cli::OptionKind::kValue,
     "a demo: the simulator's labels file (NAME.json) or a video of at least 4 fps (taken at 4 fps, its centre 4:3 part scaled to 640x480)"},
    {"box", cli::OptionKind::kValue,
     "with a demo video: the subject's first box x,y,w,h (top-left, in the video's pixels; at least 1.5 px each way once scaled to 640x480)"},
    {"detections", cli::OptionKind::kValue,
     "with a demo video: the subject's boxes from a detector, one per line: time_s,x,y,w,h (video pixels); may give the first box"},
    {"scene-seed", cli::OptionKind::kValue, "seed of the new scene to film (default 1)"},
    {"out", cli::OptionKind::kValue, "folder for the files (created)"},
    {"framing-gain", cli::OptionKind::kValue, "share of the framing error corrected per frame, 0..1 (default 0.5)"},
    {"demo-motion", cli::OptionKind::kValue,
     "with a labels file: the demo camera's motion (initial actions) and the subject's orientation from the labels (default) or estimated from the video as for a plain video: labels|estimated"},
    tools::kModelsOption,
    tools::kCutPenaltyOption,
    tools::kLeastPOption,
};
constexpr std::size_t kNumOptions = sizeof kOptions / sizeof kOptions[0];

bool make_dir(const std::string& path) { return mkdir(path.c_str(), 0755) == 0 || errno == EEXIST; }

int run(int argc, char** argv) {
  const char* cmd = "imitfilm imitate";
  cli::Args args;
  if (!args.parse(argc, argv, 1, kOptions, kNumOptions)) return fail(cli::kExitUsage, cmd, "%s", args.error());
  if (args.help()) {
    cli::print_help(cmd, "(--style-file F | --demo FILE [--box x,y,w,h] [--detections FILE]) --scene-seed N --out DIR [--demo-motion labels|estimated] [--models DIR] [--cut-penalty X] [--least-p P] [--json]",
                    "Flies the simulated drone in a new scene, imitating the demo's style segment by segment, over\n"
                    "the DJI link on a pseudo-terminal, on the flight core's runtime. Writes captured.avi,\n"
                    "side_by_side.avi (with a demo), flight.log, report.html and its plots.",
                    kOptions, kNumOptions);
    return cli::kExitOk;
  }
  const char* style_file = args.value("style-file");
  const char* demo_path = args.value("demo");
  const char* out = args.value("out");
  if ((style_file == nullptr) == (demo_path == nullptr)) {
    return fail(cli::kExitUsage, cmd, "give exactly one of --style-file F or --demo FILE (see --help)");
  }
  if (out == nullptr) return fail(cli::kExitUsage, cmd, "give --out DIR for the flight's files");
  long long seed = 1;
  if (!args.get_int("scene-seed", seed) || seed < 0) return fail(cli::kExitUsage, cmd, "--scene-seed wants a number >= 0");
  double gain = 0.5;
  if (args.has("framing-gain")) {
    double g[1];
    if (cli::parse_double_list(args.value("framing-gain"), g, 1) != 1 || !(g[0] >= 0.0 && g[0] <= 1.0)) {
      return fail(cli::kExitUsage, cmd, "--framing-gain wants a number in 0..1");
    }
    gain = g[0];
  }
  double box[4];
  const bool have_box = args.has("box");
  if (have_box && cli::parse_double_list(args.value("box"), box, 4) != 4) {
    return fail(cli::kExitUsage, cmd, "--box wants x,y,w,h in pixels, got '%s'", args.value("box"));
  }
  imitation::DemoMotion motion = imitation::DemoMotion::kLabels;
  std::string refused;
  if (!tools::read_demo_motion(args, motion, refused)) return fail(cli::kExitUsage, cmd, "%s", refused.c_str());
  if (!tools::apply_demo_reading_options(args, refused)) return fail(cli::kExitUsage, cmd, "%s", refused.c_str());
  tools::register_apps();
  imitation::DemoInput demo;
  std::vector<std::uint8_t> raw;
  try {
    if (style_file != nullptr) {
      demo = imitation::demo_from_style_file(style_file, raw);
    } else {
      demo = imitation::load_demo(demo_path, have_box ? box : nullptr, motion, args.value("detections"));
      raw = imitation::style_file_bytes(demo.style.file);
    }
  } catch (const std::exception& e) {
    return fail(cli::kExitUsage, cmd, "%s", e.what());
  }
  if (!make_dir(out)) return fail(cli::kExitIo, cmd, "cannot create '%s': %s", out, std::strerror(errno));
  imitation::JobOptions o;
  o.out_dir = out;
  o.scene_seed = static_cast<std::uint64_t>(seed);
  o.framing_gain = gain;
  if (!args.json()) {
    o.progress = [](const char* phase, double t, double total) {
      if (total > 0) {
        std::fprintf(stderr, "\r  %s: %5.1f of %4.1f s", phase, t, total);
      } else {
        std::fprintf(stderr, "\r  %s...                 \n", phase);
      }
    };
  }
  imitation::JobResult r;
  try {
    r = imitation::run_imitation(demo, raw, o, std::string("imitfilm imitate: ") + demo.description + ", scene seed " +
                                                    std::to_string(seed));
  } catch (const std::exception& e) {
    return fail(cli::kExitFailure, cmd, "%s", e.what());
  }
  if (args.json()) {
    cli::JsonWriter w(stdout, true);
    w.begin_object();
    w.field("demo", demo.description.c_str());
    w.field("scene_seed", static_cast<long long>(seed));
    w.field("models", imitation::models_in_use().dir.empty() ? "shipped" : imitation::models_in_use().dir.c_str());
    w.key("segments").begin_array();
    for (const auto& s : r.verdict.segments) {
      w.begin_object();
      w.field("demo_style", film::to_string(static_cast<film::Style>(s.demo_style)));
      w.field("start_s", s.start_s);
      w.field("duration_s", s.duration_s);
      w.field("captured_style", s.captured_style >= 0 ? film::to_string(static_cast<film::Style>(s.captured_style)) : "none");
      w.field("captured_probability", s.captured_probability);
      w.field("agreement", s.agreement);
      w.field("live_agreement", s.live_agreement);
      w.field("geometric_pass", s.geometric_pass);
      w.field("geometric", s.geometric_summary.c_str());
      w.field("hidden_by_scene", s.hidden_by_scene);
      w.field("lost_in_view", s.lost_in_view);
      w.end_object();
    }
    w.end_array();
    w.field("classified_as_demo", r.verdict.classified_ok);
    w.field("geometric_pass", r.verdict.geometric_ok);
    w.field("safety_final", film::to_string(r.flight.final_state));
    w.key("safety").begin_array();
    for (const auto& t : r.flight.transitions) {
      w.begin_object();
      w.field("t_s", t.t_s);
      w.field("state", film::to_string(t.state));
      w.field("reason", film::to_string(t.reason));
      w.end_object();
    }
    w.end_array();
    w.field("flight_s", r.flight.flight_s);
    w.field("deadline_misses", r.flight.deadline_misses);
    w.field("work_bound_exceeded", r.flight.work_bound_exceeded);
    w.field("flight_log", r.log_path.c_str());
    w.field("replay_mismatches", r.replay.mismatches);
    w.field("replay_identical", r.replay_identical);
    w.key("files").begin_array();
    for (const auto& f : r.files.files) w.value(f.first.c_str());
    w.end_array();
    w.end_object();
    w.finish();
  } else {
    std::printf("\n%s in scene %lld: %.1f s flown, safety %s\n", demo.description.c_str(), seed, r.flight.flight_s,
                film::to_string(r.flight.final_state));
    for (const auto& s : r.verdict.segments) {
      std::printf("  %-12s %5.1f s  captured as %-12s (agreement %.2f, live %.2f)  geometric %s\n",
                  film::to_string(static_cast<film::Style>(s.demo_style)), s.duration_s,
                  s.captured_style >= 0 ? film::to_string(static_cast<film::Style>(s.captured_style)) : "none", s.agreement,
                  s.live_agreement, s.geometric_pass ? "pass" : "FAIL");
    }
    std::printf("  replay of %s: %" PRIu64 " outputs, %" PRIu64 " mismatches%s\n", r.log_path.c_str(), r.replay.outputs,
                r.replay.mismatches, imitation::models_in_use().dir.empty() ? "" : " (replay it with the same --models)");
    for (const auto& f : r.files.files) std::printf("  %s\n", f.first.c_str());
  }
  return r.replay_identical ? cli::kExitOk : cli::kExitFailure;
}

}  // namespace

IMITFILM_COMMAND("imitate", "fly the simulated drone in a new scene in a demo's style (one-shot imitation)", run);
