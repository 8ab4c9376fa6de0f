// imitfilm closed-loop [--scenes N] [--styles LIST] [--mixed N] [--out DIR] [--json]
//
// The closed-loop evaluation of issue 8, reported like the paper's Tables 4 and 5: for each style,
// N demos (new seeds) each imitated in a new scene; the fraction of flights whose captured footage
// the style network classifies as the demo's style, and the fraction that the simulator's geometric
// style tests pass on the flown trajectory (an independent judge); then mixed demos: where the 0.6
// rule cut the demo against its true boundaries, and each segment's captured style.

#include <sys/stat.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/dataset/clip.hpp"
#include "sim/dataset/clip_writer.hpp"
#include "tools/common/command.hpp"
#include "tools/imitation/imitation_job.hpp"
#include "tools/imitfilm/apps.hpp"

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
};
constexpr std::size_t kNumOptions = sizeof kOptions / sizeof kOptions[0];

struct FlightRow {
  std::string demo_style;
  std::uint64_t demo_seed = 0, scene_seed = 0;
  std::vector<imitation::SegmentVerdict> segments;
  std::vector<double> true_cuts_s, found_cuts_s;
  bool demo_classified = false;  // the demo's own segments have the labelled styles
  bool classified = false, geometric = false;
  std::string safety;
  double wall_s = 0.0;
  std::string error;
};

bool make_dir(const std::string& p) { return mkdir(p.c_str(), 0755) == 0 || errno == EEXIST; }
const char* style_text(int s) { return film::to_string(static_cast<film::Style>(s)); }

FlightRow fly_one(const std::optional<sim::Style>& style, std::uint64_t demo_seed, std::uint64_t scene_seed, double duration,
                  const std::string& dir, double framing_gain) {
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
    wopt.luma = sim::LumaFormat::kY8;
    wopt.write_video = false;
    sim::write_clip(clip, dir + "/demo.avi", wopt);
    std::vector<int> true_styles;
    const auto& segs = clip.trajectory().segments();
    for (std::size_t i = 0; i < segs.size(); ++i) {
      true_styles.push_back(static_cast<int>(segs[i].style));
      if (i > 0) row.true_cuts_s.push_back(segs[i].start_s);
    }
    imitation::DemoInput demo = imitation::load_demo(dir + "/demo.json", nullptr);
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
    if (demo.style.file.n_segments == true_styles.size()) o.label_styles = true_styles;
    const imitation::JobResult r = imitation::run_imitation(
        demo, imitation::style_file_bytes(demo.style.file), o, "closed loop: " + demo.description);
    row.segments = r.verdict.segments;
    row.classified = r.verdict.classified_ok;
    row.geometric = r.verdict.geometric_ok;
    row.safety = film::to_string(r.flight.final_state);
    if (!r.replay_identical) row.error = "replay differs";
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
    cli::print_help(cmd, "[--scenes N] [--styles LIST] [--mixed N] [--out DIR] [--json]",
                    "Closed-loop evaluation (paper Tables 4 and 5): per style, N demos imitated in new scenes,\n"
                    "judged by the style network and by the simulator's geometric style tests; then mixed demos.",
                    kOptions, kNumOptions);
    return cli::kExitOk;
  }
  long long scenes = 10, mixed = 5;
  if (!args.get_int("scenes", scenes) || !args.get_int("mixed", mixed) || scenes < 0 || mixed < 0 || scenes > 1000) {
    return fail(cli::kExitUsage, cmd, "--scenes and --mixed want counts >= 0");
  }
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
      const std::uint64_t demo_seed = 100 + static_cast<std::uint64_t>(k), scene_seed = 1000 + static_cast<std::uint64_t>(k);
      const std::string dir = out + "/" + sim::to_string(st) + "_" + std::to_string(k);
      rows.push_back(fly_one(st, demo_seed, scene_seed, duration, dir, gain));
      const FlightRow& r = rows.back();
      if (!args.json()) {
        std::fprintf(stderr, "  %-12s demo %3llu scene %4llu: %s, geometric %s%s%s (%.1f s)\n", r.demo_style.c_str(),
                     static_cast<unsigned long long>(demo_seed), static_cast<unsigned long long>(scene_seed),
                     r.segments.empty() || r.segments[0].captured_style < 0 ? "none" : style_text(r.segments[0].captured_style),
                     r.geometric ? "pass" : "fail", r.error.empty() ? "" : ": ", r.error.c_str(), r.wall_s);
      }
    }
  }
  for (long long k = 0; k < mixed; ++k) {
    const std::uint64_t demo_seed = 500 + static_cast<std::uint64_t>(k), scene_seed = 2000 + static_cast<std::uint64_t>(k);
    rows.push_back(fly_one(std::nullopt, demo_seed, scene_seed, 36.0, out + "/mixed_" + std::to_string(k), gain));
    const FlightRow& r = rows.back();
    if (!args.json()) {
      std::fprintf(stderr, "  mixed        demo %3llu scene %4llu: %zu segments%s%s (%.1f s)\n",
                   static_cast<unsigned long long>(demo_seed), static_cast<unsigned long long>(scene_seed),
                   r.segments.size(), r.error.empty() ? "" : ": ", r.error.c_str(), r.wall_s);
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Table 4: per style.
  struct Agg {
    int n = 0, classified = 0, geometric = 0, demo_ok = 0;
    double live = 0;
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
    b.classified += r.segments[0].captured_style == want ? 1 : 0;
    b.geometric += r.geometric ? 1 : 0;
    b.live += r.segments[0].live_agreement;
  }
  // Table 5: mixed.
  int seg_total = 0, seg_right = 0, cuts_total = 0, cuts_within_1s = 0;
  for (const FlightRow& r : rows) {
    if (r.demo_style != "mixed") continue;
    for (double tc : r.true_cuts_s) {
      ++cuts_total;
      double best = 1e9;
      for (double fc : r.found_cuts_s) best = std::min(best, std::fabs(fc - tc));
      cuts_within_1s += best <= 1.0 ? 1 : 0;
    }
    for (const auto& s : r.segments) {
      ++seg_total;
      seg_right += s.captured_style == s.demo_style ? 1 : 0;
    }
  }

  const std::string md_path = out + "/closed_loop.md";
  if (std::FILE* md = std::fopen(md_path.c_str(), "w")) {
    std::fprintf(md, "# Closed-loop imitation (imitfilm closed-loop)\n\n%lld demos per style, each imitated in a new scene; %.0f s wall.\n\n",
                 scenes, wall);
    std::fprintf(md, "| style | flights | demo classified | footage classified as the demo's style | geometric judge passes | live self-check agreement |\n|---|---|---|---|---|---|\n");
    for (const sim::Style st : styles) {
      const Agg& a = agg[static_cast<std::size_t>(st)];
      if (a.n == 0) continue;
      std::fprintf(md, "| %s | %d | %.2f | %.2f | %.2f | %.2f |\n", sim::to_string(st), a.n, double(a.demo_ok) / a.n,
                   double(a.classified) / a.n, double(a.geometric) / a.n, a.live / a.n);
    }
    std::fprintf(md, "\nMixed demos: %d of %d true boundaries found within 1 s; %d of %d segments captured in the demo segment's style.\n",
                 cuts_within_1s, cuts_total, seg_right, seg_total);
    std::fclose(md);
  }
  if (args.json()) {
    cli::JsonWriter w(stdout, true);
    w.begin_object();
    w.field("scenes_per_style", scenes);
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
      w.end_object();
    }
    w.end_array();
    w.key("mixed").begin_object();
    w.field("demos", mixed);
    w.field("boundaries", cuts_total);
    w.field("boundaries_within_1s", cuts_within_1s);
    w.field("segments", seg_total);
    w.field("segments_right", seg_right);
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
        w.end_object();
      }
      w.end_array();
      w.field("safety_final", r.safety.c_str());
      w.field("error", r.error.c_str());
      w.field("wall_s", r.wall_s);
      w.end_object();
    }
    w.end_array();
    w.field("report", md_path.c_str());
    w.field("wall_s", wall);
    w.end_object();
    w.finish();
  } else {
    std::printf("closed loop, %lld demos per style (%.0f s):\n", scenes, wall);
    std::printf("  %-12s %7s %9s %11s %10s %6s\n", "style", "flights", "demo ok", "classified", "geometric", "live");
    for (const sim::Style st : styles) {
      const Agg& a = agg[static_cast<std::size_t>(st)];
      if (a.n == 0) continue;
      std::printf("  %-12s %7d %9.2f %11.2f %10.2f %6.2f\n", sim::to_string(st), a.n, double(a.demo_ok) / a.n,
                  double(a.classified) / a.n, double(a.geometric) / a.n, a.live / a.n);
    }
    if (mixed > 0) {
      std::printf("  mixed: %d of %d boundaries within 1 s, %d of %d segments captured right\n", cuts_within_1s, cuts_total,
                  seg_right, seg_total);
    }
    std::printf("  report: %s\n", md_path.c_str());
  }
  return cli::kExitOk;
}

}  // namespace

IMITFILM_COMMAND("closed-loop", "closed-loop evaluation: imitation flights in new scenes, judged per style (Tables 4, 5)", run);
