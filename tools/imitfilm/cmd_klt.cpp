// imitfilm klt: track points between two images with the flight KLT kernel (kernels/klt), for
// checking it against other trackers by hand. Host only: OpenCV reads the PNGs.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "kernels/klt/pyramid.hpp"
#include "kernels/klt/tracker.hpp"
#include "tools/common/command.hpp"

namespace {

namespace klt = imitfilm::klt;
namespace cli = imitfilm::cli;

constexpr const char* kName = "imitfilm klt";

const cli::OptionSpec kSpecs[] = {
    {"prev", cli::OptionKind::kValue, "previous image (PNG or any format OpenCV reads), 8-bit grey"},
    {"next", cli::OptionKind::kValue, "next image, same size"},
    {"points", cli::OptionKind::kValue, "text file, one 'x y' per line (points in the previous image)"},
    {"win", cli::OptionKind::kValue, "window side in pixels, 3..31 (default 21)"},
    {"levels", cli::OptionKind::kValue, "pyramid levels above the base, 0..4 (default 3)"},
    {"iters", cli::OptionKind::kValue, "iterations per level, 0..100 (default 30)"},
    {"eps", cli::OptionKind::kValue, "stop when the step is below this, pixels (default 0.01)"},
    {"min-eig", cli::OptionKind::kValue, "minimum eigenvalue threshold (default 1e-4)"},
    {"path", cli::OptionKind::kValue, "auto|scalar|sse41|avx2|neon (default auto)"},
    {"in-image", cli::OptionKind::kFlag, "also lose points that end outside the image (not in OpenCV)"},
};

bool parse_path(const char* s, klt::Path& out) {
  const klt::Path all[] = {klt::Path::kAuto, klt::Path::kScalar, klt::Path::kSse41, klt::Path::kAvx2, klt::Path::kNeon};
  for (klt::Path p : all) {
    if (std::strcmp(s, klt::to_string(p)) == 0) {
      out = p;
      return true;
    }
  }
  return false;
}

int run_klt(int argc, char** argv) {
  cli::Args args;
  if (!args.parse(argc, argv, 1, kSpecs, sizeof(kSpecs) / sizeof(kSpecs[0]))) {
    return cli::fail(cli::kExitUsage, kName, "%s; run 'imitfilm klt --help'", args.error());
  }
  if (args.help()) {
    cli::print_help(kName, "--prev A.png --next B.png --points P.txt [options]",
                    "Pyramidal Lucas-Kanade (OpenCV-compatible) from A to B. Prints one line per input point:\n"
                    "'x y status error' (tracked position in B, 1 kept / 0 lost, mean |B - A| over the window).",
                    kSpecs, sizeof(kSpecs) / sizeof(kSpecs[0]));
    return cli::kExitOk;
  }
  if (!args.has("prev") || !args.has("next") || !args.has("points")) {
    return cli::fail(cli::kExitUsage, kName, "--prev, --next and --points are required; run 'imitfilm klt --help'");
  }
  klt::KltParams prm;
  long long win = prm.win;
  long long levels = prm.levels;
  long long iters = prm.max_iters;
  double eps = prm.eps;
  double min_eig = prm.min_eig;
  if (!args.get_int("win", win) || !args.get_int("levels", levels) || !args.get_int("iters", iters) ||
      !args.get_double("eps", eps) || !args.get_double("min-eig", min_eig)) {
    return cli::fail(cli::kExitUsage, kName, "%s", args.error());
  }
  if (win < klt::kMinWin || win > klt::kMaxWin || levels < 0 || levels > klt::kMaxLevelsAboveBase || iters < 0 ||
      iters > klt::kMaxIters || !(eps >= 0 && eps <= 10) || !(min_eig >= 0 && std::isfinite(min_eig))) {
    return cli::fail(cli::kExitUsage, kName,
                     "parameter out of range: --win 3..31, --levels 0..4, --iters 0..100, --eps 0..10, --min-eig >= 0");
  }
  prm.win = static_cast<int32_t>(win);
  prm.levels = static_cast<int32_t>(levels);
  prm.max_iters = static_cast<int32_t>(iters);
  prm.eps = eps;
  prm.min_eig = static_cast<float>(min_eig);
  prm.check_in_image = args.has("in-image");
  if (args.has("path") && !parse_path(args.value("path"), prm.path)) {
    return cli::fail(cli::kExitUsage, kName, "unknown --path '%s': use auto, scalar, sse41, avx2 or neon",
                     args.value("path"));
  }
  if (!klt::path_available(prm.path)) {
    return cli::fail(cli::kExitUsage, kName, "path '%s' is not available on this machine; use --path auto",
                     klt::to_string(prm.path));
  }
  const cv::Mat a = cv::imread(args.value("prev"), cv::IMREAD_GRAYSCALE);
  const cv::Mat b = cv::imread(args.value("next"), cv::IMREAD_GRAYSCALE);
  if (a.empty()) {
    return cli::fail(cli::kExitIo, kName, "cannot read image '%s'", args.value("prev"));
  }
  if (b.empty()) {
    return cli::fail(cli::kExitIo, kName, "cannot read image '%s'", args.value("next"));
  }
  if (a.size() != b.size()) {
    return cli::fail(cli::kExitUsage, kName, "images differ in size (%dx%d and %dx%d); give two frames of one camera",
                     a.cols, a.rows, b.cols, b.rows);
  }
  std::FILE* pf = std::fopen(args.value("points"), "r");
  if (pf == nullptr) {
    return cli::fail(cli::kExitIo, kName, "cannot open points file '%s': %s", args.value("points"), std::strerror(errno));
  }
  std::vector<klt::Point2f> pts;
  char line[256];
  int lineno = 0;
  while (std::fgets(line, sizeof(line), pf) != nullptr) {
    ++lineno;
    char* s = line;
    while (*s == ' ' || *s == '\t') {
      ++s;
    }
    if (*s == '\n' || *s == '\r' || *s == '\0' || *s == '#') {
      continue;
    }
    char* end = nullptr;
    const float x = std::strtof(s, &end);
    char* end2 = nullptr;
    const float y = end != s ? std::strtof(end, &end2) : 0.0f;
    if (end == s || end2 == end) {
      std::fclose(pf);
      return cli::fail(cli::kExitUsage, kName, "%s:%d: expected 'x y'", args.value("points"), lineno);
    }
    pts.push_back(klt::Point2f{x, y});
  }
  std::fclose(pf);
  if (pts.size() > static_cast<size_t>(klt::kMaxPoints)) {
    return cli::fail(cli::kExitUsage, kName, "%zu points: at most %d per call", pts.size(), klt::kMaxPoints);
  }
  auto pa = std::make_unique<klt::Pyramid>();
  auto pb = std::make_unique<klt::Pyramid>();
  klt::Status st = pa->build(klt::ImageView{a.ptr<uint8_t>(), a.cols, a.rows, static_cast<int32_t>(a.step)}, prm.levels, prm.win);
  if (st == klt::Status::kOk) {
    st = pb->build(klt::ImageView{b.ptr<uint8_t>(), b.cols, b.rows, static_cast<int32_t>(b.step)}, prm.levels, prm.win);
  }
  if (st != klt::Status::kOk) {
    return cli::fail(cli::kExitUsage, kName, "cannot build the pyramid: %s (images up to %dx%d)", klt::to_string(st),
                     klt::kMaxWidth, klt::kMaxHeight);
  }
  std::vector<klt::Point2f> out(pts.size());
  std::vector<klt::PointStatus> status(pts.size());
  std::vector<float> err(pts.size());
  st = klt::track(*pa, *pb, pts.data(), static_cast<int32_t>(pts.size()), prm, out.data(), status.data(), err.data());
  if (st != klt::Status::kOk) {
    return cli::fail(cli::kExitUsage, kName, "tracking failed: %s", klt::to_string(st));
  }
  if (args.json()) {
    cli::JsonWriter j(stdout);
    j.begin_object().field("path", klt::to_string(prm.path == klt::Path::kAuto ? klt::best_path() : prm.path));
    j.key("points").begin_array();
    for (size_t i = 0; i < pts.size(); ++i) {
      j.begin_object()
          .field("x", out[i].x)
          .field("y", out[i].y)
          .field("status", status[i] == klt::PointStatus::kTracked ? 1 : 0)
          .field("reason", klt::to_string(status[i]))
          .field("error", err[i])
          .end_object();
    }
    j.end_array().end_object();
    j.finish();
  } else {
    for (size_t i = 0; i < pts.size(); ++i) {
      std::printf("%.6f %.6f %d %.6f\n", static_cast<double>(out[i].x), static_cast<double>(out[i].y),
                  status[i] == klt::PointStatus::kTracked ? 1 : 0, static_cast<double>(err[i]));
    }
  }
  return cli::kExitOk;
}

}  // namespace

IMITFILM_COMMAND("klt", "track points between two images (OpenCV-compatible pyramidal LK)", run_klt);
