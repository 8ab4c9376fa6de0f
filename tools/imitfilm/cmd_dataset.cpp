// imitfilm dataset: the paper's dataset (146 clips, 3218 s) times --scale, simulated. See sim/README.md.

#include <opencv2/core/utility.hpp>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>

#include "sim/dataset/dataset_writer.hpp"
#include "tools/common/command.hpp"

namespace {

using namespace imitfilm;

constexpr const char* kName = "imitfilm dataset";

const cli::OptionSpec kSpecs[] = {
    {"out", cli::OptionKind::kValue, "output folder (created if needed)"},
    {"seed", cli::OptionKind::kValue, "dataset seed (default 1)"},
    {"scale", cli::OptionKind::kValue, "K: K times the paper's clip counts and seconds (default 1, at most 100)"},
    {"threads", cli::OptionKind::kValue, "render threads, 1 or 2 (default 2)"},
    {"later-shots", cli::OptionKind::kValue,
     "share 0-1 of the train clips filmed as a mixed demo's later shot: after 6-12 s of another style, from the hand-over on (default 0)"},
    {"luma", cli::OptionKind::kValue, "exact luma frames: y8 (raw, default), ffv1 (lossless .mkv, slower) or none"},
    {"no-video", cli::OptionKind::kFlag, "skip the .avi files (labels and .y8 only)"},
};

int run(int argc, char** argv) {
  cli::Args args;
  if (!args.parse(argc, argv, 1, kSpecs, sizeof kSpecs / sizeof kSpecs[0])) {
    return cli::fail(cli::kExitUsage, kName, "%s (see --help)", args.error());
  }
  if (args.help()) {
    cli::print_help(kName, "--out DIR [--seed N] [--scale K] [--later-shots SHARE] [--json]",
                    "Writes K x the paper's dataset: 146 clips (fly-by/fly-through/follow/orbiting/super-dolly\n"
                    "21/42/30/28/25, 452/976/670/587/533 s, 5-50 s each, 4 fps), split 97/49, into DIR/clips/,\n"
                    "then DIR/index.json (written last).",
                    kSpecs, sizeof kSpecs / sizeof kSpecs[0]);
    return cli::kExitOk;
  }
  const char* out = args.value("out");
  if (out == nullptr) return cli::fail(cli::kExitUsage, kName, "--out DIR is required");
  long long seed = 1, scale = 1, threads = 2;
  if (!args.get_int("seed", seed) || !args.get_int("scale", scale) || !args.get_int("threads", threads)) {
    return cli::fail(cli::kExitUsage, kName, "%s", args.error());
  }
  if (seed < 0) return cli::fail(cli::kExitUsage, kName, "--seed must be >= 0, got %lld", seed);
  if (scale < 1 || scale > 100) return cli::fail(cli::kExitUsage, kName, "--scale must be 1-100, got %lld", scale);
  if (threads < 1 || threads > 2) return cli::fail(cli::kExitUsage, kName, "--threads must be 1 or 2, got %lld", threads);
  double later_shots = 0.0;
  if (!args.get_double("later-shots", later_shots)) return cli::fail(cli::kExitUsage, kName, "%s", args.error());
  if (!(later_shots >= 0.0 && later_shots <= 1.0)) {
    return cli::fail(cli::kExitUsage, kName, "--later-shots must be a share 0-1, got %g", later_shots);
  }

  cv::setNumThreads(1);  // the workers are the parallelism; bit-stable frames
  sim::DatasetOptions o;
  o.seed = static_cast<std::uint64_t>(seed);
  o.scale = static_cast<int>(scale);
  o.threads = static_cast<int>(threads);
  o.later_shot_share = later_shots;
  o.clip.write_video = !args.has("no-video");
  const auto luma = sim::parse_luma_format(args.value_or("luma", "y8"));
  if (!luma) return cli::fail(cli::kExitUsage, kName, "--luma must be y8, ffv1 or none");
  o.clip.luma = *luma;
  const bool tty = isatty(STDERR_FILENO) != 0;
  if (tty) {
    o.progress = [](int done, int total) {
      std::fprintf(stderr, "\rimitfilm dataset: %d/%d clips", done, total);
      if (done == total) std::fprintf(stderr, "\n");
    };
  }
  sim::DatasetSummary s;
  try {
    s = sim::write_dataset(out, o);
  } catch (const std::invalid_argument& e) {
    return cli::fail(cli::kExitUsage, kName, "%s", e.what());
  } catch (const std::exception& e) {
    if (tty) std::fprintf(stderr, "\n");
    return cli::fail(cli::kExitIo, kName, "%s (no index.json was written)", e.what());
  }
  const double fps_core = s.render_s > 0 ? static_cast<double>(s.frames) / s.render_s : 0.0;
  if (args.json()) {
    cli::JsonWriter j(stdout, true);
    j.begin_object();
    j.field("index", s.index_path.c_str()).field("seed", seed).field("scale", scale).field("later_shots", later_shots);
    j.field("clips", static_cast<long long>(s.plan.size())).field("total_seconds", s.total_seconds);
    j.field("frames", s.frames).field("fps", 4.0);
    int train = 0, test = 0;
    for (int k = 0; k < sim::kStyleCount; ++k) train += s.train_per_style[k], test += s.test_per_style[k];
    j.key("splits").begin_object().field("train", train).field("test", test).end_object();
    j.key("styles").begin_object();
    for (int k = 0; k < sim::kStyleCount; ++k) {
      j.key(sim::to_string(sim::kAllStyles[k])).begin_object();
      j.field("clips", s.clips_per_style[k]).field("seconds", s.seconds_per_style[k]);
      j.field("train", s.train_per_style[k]).field("test", s.test_per_style[k]);
      j.end_object();
    }
    j.end_object();
    j.field("render_frames_per_s_per_core", fps_core);
    j.field("render_threads", o.threads);
    j.field("wall_s", s.wall_s);
    j.field("frames_per_s_wall", s.wall_s > 0 ? static_cast<double>(s.frames) / s.wall_s : 0.0);
    j.end_object();
    j.finish();
  } else {
    std::printf("%s: %zu clips, %.0f s, %lld frames; rendering %.0f frames/s per core, %.1f s wall\n",
                s.index_path.c_str(), s.plan.size(), s.total_seconds, s.frames, fps_core, s.wall_s);
  }
  return cli::kExitOk;
}

}  // namespace

IMITFILM_COMMAND("dataset", "write a simulated dataset with the paper's counts", run);
