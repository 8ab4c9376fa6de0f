// imitfilm demo [--out DIR] [--style STYLE|mixed] [--seed N] [--scene-seed N] [--json]: the main job.
//
// One-shot imitation filming end to end, with no hardware (DESIGN.md section 11):
//   1. renders a demo clip in the simulator (a person filmed in one of the five styles, or mixed);
//   2. extracts its style with the shipped integer networks (the curve, the segments, a style file);
//   3. flies the simulated M100 in a new scene over the DJI link on a pseudo-terminal, the flight
//      core's filming app on the fixed-rate runtime imitating each segment in order;
//   4. judges the footage (the style network, and the simulator's geometric style tests), writes the
//      captured video, the side-by-side video, the report and the flight log, and replays the log to
//      check that every output is reproduced bit for bit.

#include <sys/stat.h>

#include <cerrno>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

#include "sim/dataset/clip.hpp"
#include "sim/dataset/clip_writer.hpp"
#include "tools/common/command.hpp"
#include "tools/imitation/imitation_job.hpp"
#include "tools/imitfilm/apps.hpp"

namespace {

using namespace imitfilm;
using cli::fail;

constexpr cli::OptionSpec kOptions[] = {
    {"out", cli::OptionKind::kValue, "folder for the demo's files (default: imitfilm-demo)"},
    {"style", cli::OptionKind::kValue, "style of the demo: fly-by, fly-through, follow, orbiting, super-dolly or mixed (default orbiting)"},
    {"seed", cli::OptionKind::kValue, "seed of the demo clip (default 3)"},
    {"scene-seed", cli::OptionKind::kValue, "seed of the new scene the drone films (default 5)"},
    {"duration", cli::OptionKind::kValue, "length of the demo in seconds (default 20)"},
};
constexpr std::size_t kNumOptions = sizeof kOptions / sizeof kOptions[0];

bool make_dir(const std::string& path) { return mkdir(path.c_str(), 0755) == 0 || errno == EEXIST; }
double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
const char* style_text(int s) { return film::to_string(static_cast<film::Style>(s)); }

int run(int argc, char** argv) {
  const char* cmd = "imitfilm demo";
  cli::Args args;
  if (!args.parse(argc, argv, 1, kOptions, kNumOptions)) return fail(cli::kExitUsage, cmd, "%s", args.error());
  if (args.help()) {
    cli::print_help(cmd, "[--out DIR] [--style STYLE|mixed] [--seed N] [--scene-seed N] [--duration S] [--json]",
                    "The main job: renders a demo video in the simulator, extracts its filming style, flies the\n"
                    "simulated drone in a new scene over the DJI link imitating it, and writes the captured video,\n"
                    "a side-by-side video, a report with plots and the flight log (replayed to check every output).",
                    kOptions, kNumOptions);
    return cli::kExitOk;
  }
  long long seed = 3, scene_seed = 5;
  if (!args.get_int("seed", seed) || !args.get_int("scene-seed", scene_seed) || seed < 0 || scene_seed < 0) {
    return fail(cli::kExitUsage, cmd, "--seed and --scene-seed want numbers >= 0");
  }
  double duration = 20.0;
  if (args.has("duration")) {
    double d[1];
    if (cli::parse_double_list(args.value("duration"), d, 1) != 1 || !(d[0] >= 4.0 && d[0] <= 60.0)) {
      return fail(cli::kExitUsage, cmd, "--duration wants seconds in 4..60 (a style needs at least 2 s of snippets)");
    }
    duration = d[0];
  }
  const std::string style_name = args.value_or("style", "orbiting");
  std::optional<sim::Style> style;
  if (style_name != "mixed") {
    style = sim::parse_style(style_name);
    if (!style) {
      return fail(cli::kExitUsage, cmd, "unknown style '%s': use fly-by, fly-through, follow, orbiting, super-dolly or mixed",
                  style_name.c_str());
    }
  }
  const std::string out = args.value_or("out", "imitfilm-demo");
  if (!make_dir(out)) {
    return fail(cli::kExitIo, cmd, "cannot create the output folder '%s': %s", out.c_str(), std::strerror(errno));
  }
  tools::register_apps();
  const auto t0 = std::chrono::steady_clock::now();
  const bool quiet = args.json();
  auto say = [&](const char* text) {
    if (!quiet) std::fprintf(stderr, "  %s\n", text);
  };

  // 1. The demo.
  say("rendering the demo...");
  imitation::DemoInput demo;
  std::string demo_video = out + "/demo.avi";
  try {
    sim::ClipSpec spec;
    spec.style = style;
    spec.seed = static_cast<std::uint64_t>(seed);
    spec.duration_s = duration;
    sim::Clip clip(spec);
    sim::ClipWriteOptions wopt;
    wopt.luma = sim::LumaFormat::kY8;
    sim::write_clip(clip, demo_video, wopt);
  } catch (const std::exception& e) {
    return fail(cli::kExitIo, cmd, "the demo could not be written: %s", e.what());
  }
  const double render_s = since(t0);
  // 2. Its style.
  say("extracting its style...");
  const std::string style_path = out + "/demo.style";
  std::vector<std::uint8_t> raw;
  try {
    demo = imitation::load_demo(out + "/demo.json", nullptr);
    demo.description = std::string(style ? sim::to_string(*style) : "mixed") + " demo, seed " + std::to_string(seed);
    imitation::write_style_file(demo.style.file, style_path);
    raw = imitation::style_file_bytes(demo.style.file);
  } catch (const std::exception& e) {
    return fail(cli::kExitFailure, cmd, "the demo's style could not be extracted: %s", e.what());
  }
  const double style_s = since(t0) - render_s;
  // 3-4. The imitation flight, its files, the replay.
  say("flying the imitation in a new scene...");
  imitation::JobOptions o;
  o.out_dir = out;
  o.scene_seed = static_cast<std::uint64_t>(scene_seed);
  imitation::JobResult r;
  try {
    r = imitation::run_imitation(demo, raw, o,
                                 "imitfilm demo: " + demo.description + ", new scene seed " + std::to_string(scene_seed));
  } catch (const std::exception& e) {
    return fail(cli::kExitFailure, cmd, "%s", e.what());
  }
  const double wall_s = since(t0);
  char digest[17];
  std::snprintf(digest, sizeof digest, "%016" PRIx64, r.replay.digest);

  if (args.json()) {
    cli::JsonWriter w(stdout, true);
    w.begin_object();
    w.field("demo_video", demo_video.c_str());
    w.field("style_file", style_path.c_str());
    w.key("demo_segments").begin_array();
    for (std::size_t i = 0; i < demo.style.file.n_segments; ++i) {
      const film::StyleSegment& s = demo.style.file.segments[i];
      w.begin_object();
      w.field("style", style_text(s.style));
      w.field("start_s", static_cast<double>(s.start_s));
      w.field("duration_s", static_cast<double>(s.duration_s));
      w.field("probability", static_cast<double>(s.probability[s.style]));
      w.end_object();
    }
    w.end_array();
    w.key("captured_segments").begin_array();
    for (const auto& s : r.verdict.segments) {
      w.begin_object();
      w.field("demo_style", style_text(s.demo_style));
      w.field("captured_style", s.captured_style >= 0 ? style_text(s.captured_style) : "none");
      w.field("agreement", s.agreement);
      w.field("live_agreement", s.live_agreement);
      w.field("geometric_pass", s.geometric_pass);
      w.end_object();
    }
    w.end_array();
    w.field("classified_as_demo", r.verdict.classified_ok);
    w.field("geometric_pass", r.verdict.geometric_ok);
    w.field("safety_final", film::to_string(r.flight.final_state));
    w.field("flight_s", r.flight.flight_s);
    w.field("deadline_misses", r.flight.deadline_misses);
    w.field("flight_log", r.log_path.c_str());
    w.field("replay_outputs", r.replay.outputs);
    w.field("replay_mismatches", r.replay.mismatches);
    w.field("replay_digest", digest);
    w.field("replay_identical", r.replay_identical);
    w.key("files").begin_array();
    w.value(demo_video.c_str());
    w.value(style_path.c_str());
    for (const auto& f : r.files.files) w.value(f.first.c_str());
    w.value(r.log_path.c_str());
    w.end_array();
    w.field("wall_s", wall_s);
    w.end_object();
    w.finish();
  } else {
    std::printf("imitfilm demo: one-shot imitation filming in simulation\n");
    std::printf("  demo          %s: %s (%.0f s)\n", demo.description.c_str(), demo_video.c_str(), duration);
    std::printf("  its style     ");
    for (std::size_t i = 0; i < demo.style.file.n_segments; ++i) {
      const film::StyleSegment& s = demo.style.file.segments[i];
      std::printf("%s%s %.1f s (p %.2f)", i ? ", " : "", style_text(s.style), static_cast<double>(s.duration_s),
                  static_cast<double>(s.probability[s.style]));
    }
    std::printf(" -> %s\n", style_path.c_str());
    std::printf("  flight        %.1f s in new scene %lld over the DJI link; safety at the end: %s; %" PRIu64
                " deadline misses\n",
                r.flight.flight_s, scene_seed, film::to_string(r.flight.final_state), r.flight.deadline_misses);
    for (const auto& s : r.verdict.segments) {
      std::printf("  captured      %s segment classified as %s (%.0f %% of its snippets; live self-check %.0f %%), "
                  "geometric judge %s\n",
                  style_text(s.demo_style), s.captured_style >= 0 ? style_text(s.captured_style) : "none",
                  100.0 * s.agreement, 100.0 * s.live_agreement, s.geometric_pass ? "passes" : "fails");
    }
    std::printf("  replay        %" PRIu64 " outputs, %" PRIu64 " mismatches, digest %s %s\n", r.replay.outputs,
                r.replay.mismatches, digest, r.replay_identical ? "(identical)" : "(DIFFERS)");
    std::printf("  files         %s/report.html  (captured.avi, side_by_side.avi, flight.log, demo.*)\n", out.c_str());
    std::printf("  took %.1f s; replay it again with: imitfilm replay %s\n", wall_s, r.log_path.c_str());
  }
  (void)style_s;
  return r.replay_identical ? cli::kExitOk : cli::kExitFailure;
}

}  // namespace

IMITFILM_COMMAND("demo", "the main job: render a demo, extract its style, imitate it in a new scene, replay the flight", run);
