// imitfilm render: one simulated clip (video, raw luma, labels). See sim/README.md.

#include <opencv2/core/utility.hpp>

#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "sim/dataset/atomic_file.hpp"
#include "sim/dataset/clip.hpp"
#include "sim/dataset/clip_writer.hpp"
#include "tools/common/command.hpp"

namespace {

using namespace imitfilm;

constexpr const char* kName = "imitfilm render";

const cli::OptionSpec kSpecs[] = {
    {"style", cli::OptionKind::kValue, "fly-by | fly-through | follow | orbiting | super-dolly | mixed"},
    {"seed", cli::OptionKind::kValue, "scene, subject and trajectory seed (default 1)"},
    {"out", cli::OptionKind::kValue, "video file (.avi); NAME.y8 (raw luma) and NAME.json (labels) go beside it"},
    {"duration", cli::OptionKind::kValue, "seconds, 1-600 (default 20)"},
    {"segments", cli::OptionKind::kValue, "mixed only: 2 or 3 segments (default random)"},
    {"luma", cli::OptionKind::kValue, "exact luma frames: y8 (raw, default), ffv1 (lossless .mkv, slower) or none"},
    {"no-video", cli::OptionKind::kFlag, "skip the .avi (labels and .y8 only)"},
};

int run(int argc, char** argv) {
  cli::Args args;
  if (!args.parse(argc, argv, 1, kSpecs, sizeof kSpecs / sizeof kSpecs[0])) {
    return cli::fail(cli::kExitUsage, kName, "%s (see --help)", args.error());
  }
  if (args.help()) {
    cli::print_help(kName, "--style STYLE|mixed --seed N --out FILE.avi [--duration S]",
                    "Renders one simulated clip at 4 fps, 640x480: FILE.avi (MJPG), FILE.y8 (exact luma frames)\n"
                    "and FILE.json (per-frame ground truth: poses, box, orientation, action a_t, style).",
                    kSpecs, sizeof kSpecs / sizeof kSpecs[0]);
    return cli::kExitOk;
  }
  const char* style_text = args.value("style");
  if (style_text == nullptr) return cli::fail(cli::kExitUsage, kName, "--style is required (a style name or mixed)");
  sim::ClipSpec spec;
  const std::string style_name = style_text;
  if (style_name != "mixed") {
    const auto s = sim::parse_style(style_name);
    if (!s) {
      return cli::fail(cli::kExitUsage, kName,
                       "unknown style '%s': use fly-by, fly-through, follow, orbiting, super-dolly or mixed",
                       style_text);
    }
    spec.style = *s;
  }
  long long seed = 1;
  if (!args.get_int("seed", seed)) return cli::fail(cli::kExitUsage, kName, "%s", args.error());
  if (seed < 0) return cli::fail(cli::kExitUsage, kName, "--seed must be >= 0, got %lld", seed);
  spec.seed = static_cast<std::uint64_t>(seed);
  double duration = 20.0;
  if (!args.get_double("duration", duration)) return cli::fail(cli::kExitUsage, kName, "%s", args.error());
  if (!(duration >= sim::Clip::kMinDurationS && duration <= sim::Clip::kMaxDurationS)) {
    return cli::fail(cli::kExitUsage, kName, "--duration must be within 1-600 seconds, got %g", duration);
  }
  spec.duration_s = duration;
  long long segments = 0;
  if (!args.get_int("segments", segments)) return cli::fail(cli::kExitUsage, kName, "%s", args.error());
  if (segments != 0 && (segments < 2 || segments > 3 || spec.style)) {
    return cli::fail(cli::kExitUsage, kName, "--segments is 2 or 3 and only for --style mixed");
  }
  spec.mixed_segments = static_cast<int>(segments);
  const char* out = args.value("out");
  if (out == nullptr) return cli::fail(cli::kExitUsage, kName, "--out FILE.avi is required");

  cv::setNumThreads(1);  // bit-stable frames whatever the core count
  const std::filesystem::path out_path(out);
  try {
    sim::ensure_writable_dir(out_path.has_parent_path() ? out_path.parent_path().string() : ".");
  } catch (const std::exception& e) {
    return cli::fail(cli::kExitIo, kName, "%s; choose a writable --out location", e.what());
  }
  sim::ClipWriteOptions options;
  options.write_video = !args.has("no-video");
  const auto luma = sim::parse_luma_format(args.value_or("luma", "y8"));
  if (!luma) return cli::fail(cli::kExitUsage, kName, "--luma must be y8, ffv1 or none");
  options.luma = *luma;
  sim::ClipWriteStats st;
  try {
    sim::Clip clip(spec);
    st = sim::write_clip(clip, out, options);
  } catch (const std::invalid_argument& e) {
    return cli::fail(cli::kExitUsage, kName, "%s", e.what());
  } catch (const std::exception& e) {
    return cli::fail(cli::kExitIo, kName, "%s", e.what());
  }
  const sim::ClipFiles files = sim::clip_files_for(out, options.luma);
  char digest[20];
  std::snprintf(digest, sizeof digest, "%016" PRIx64, st.digest);
  const double fps = st.render_s > 0 ? st.frames / st.render_s : 0.0;
  if (args.json()) {
    cli::JsonWriter j(stdout, true);
    j.begin_object();
    j.field("style", style_name.c_str()).field("seed", static_cast<long long>(spec.seed));
    j.field("duration_s", spec.duration_s).field("frames", st.frames);
    j.field("video", options.write_video ? files.video.c_str() : "").field("luma", files.luma.c_str());
    j.field("labels", files.labels.c_str()).field("digest", digest);
    j.field("render_fps", fps).field("total_s", st.total_s);
    j.end_object();
    j.finish();
  } else {
    std::printf("%s: %d frames, digest %s, rendered at %.0f frames/s\n", files.labels.c_str(), st.frames, digest, fps);
  }
  return cli::kExitOk;
}

}  // namespace

IMITFILM_COMMAND("render", "render one simulated clip (video, luma, labels)", run);
