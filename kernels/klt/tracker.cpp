// Tracker driver: validation, path selection, the per-point loop. See tracker.hpp.
#include "kernels/klt/tracker.hpp"

#include <cmath>

#include "kernels/klt/lk_kernels.hpp"
#include "kernels/klt/lk_point.hpp"

namespace imitfilm::klt {
namespace {

struct TableKernels {
  const KernelTable* t;
  PatchSums extract(const LevelView& lv, int32_t x0, int32_t y0, const Weights& w, int32_t win, Patch& p) const {
    return t->extract(lv, x0, y0, w, win, p);
  }
  void iterate(const LevelView& lv, int32_t x0, int32_t y0, const Weights& w, int32_t win, const Patch& p,
               int64_t b[2]) const {
    t->iterate(lv, x0, y0, w, win, p, b);
  }
  int64_t error(const LevelView& lv, int32_t x0, int32_t y0, const Weights& w, int32_t win, const Patch& p) const {
    return t->error(lv, x0, y0, w, win, p);
  }
};

const KernelTable* table_for(Path p) {
  switch (p) {
    case Path::kScalar:
      return &kScalarKernels;
#if defined(IMITFILM_KLT_HAVE_X86)
    case Path::kSse41:
      return &kSse41Kernels;
    case Path::kAvx2:
      return &kAvx2Kernels;
#endif
#if defined(IMITFILM_KLT_HAVE_NEON)
    case Path::kNeon:
      return &kNeonKernels;
#endif
    default:
      return nullptr;
  }
}

}  // namespace

bool path_available(Path p) {
  switch (p) {
    case Path::kAuto:
    case Path::kScalar:
      return true;
#if defined(IMITFILM_KLT_HAVE_X86)
    case Path::kSse41:
      return __builtin_cpu_supports("sse4.1");
    case Path::kAvx2:
      return __builtin_cpu_supports("avx2");
#endif
#if defined(IMITFILM_KLT_HAVE_NEON)
    case Path::kNeon:
      return true;  // Advanced SIMD is mandatory on ARMv8-A
#endif
    default:
      return false;
  }
}

Path best_path() {
  if (path_available(Path::kAvx2)) {
    return Path::kAvx2;
  }
  if (path_available(Path::kSse41)) {
    return Path::kSse41;
  }
  if (path_available(Path::kNeon)) {
    return Path::kNeon;
  }
  return Path::kScalar;
}

Status validate(const KltParams& p) {
  if (p.win < kMinWin || p.win > kMaxWin || p.levels < 0 || p.levels > kMaxLevelsAboveBase || p.max_iters < 0 ||
      p.max_iters > kMaxIters || !(p.eps >= 0.0 && p.eps <= 10.0) || !std::isfinite(p.min_eig) || p.min_eig < 0.0f) {
    return Status::kBadParameter;
  }
  return Status::kOk;
}

Status track_levels(const LevelView* prev, const LevelView* next, int32_t max_level, const Point2f* prev_pts,
                    int32_t n, const KltParams& params, Point2f* next_pts, PointStatus* status, float* err) {
  const Status v = validate(params);
  if (v != Status::kOk) {
    return v;
  }
  if (n < 0 || n > kMaxPoints) {
    return Status::kTooManyPoints;
  }
  if (max_level < 0 || max_level > kMaxLevelsAboveBase) {
    return Status::kBadParameter;
  }
  if (n > 0 && (prev_pts == nullptr || next_pts == nullptr || status == nullptr)) {
    return Status::kBadParameter;
  }
  const Path path = params.path == Path::kAuto ? best_path() : params.path;
  if (!path_available(path)) {
    return Status::kPathUnavailable;
  }
  const KernelTable* table = table_for(path);
  if (table == nullptr) {
    return Status::kPathUnavailable;
  }
  const TableKernels k{table};
  const PointParams pp{params.win, params.max_iters, params.eps * params.eps, params.min_eig, params.check_in_image};
  Patch patch;
  for (int32_t i = 0; i < n; ++i) {
    float e = 0.0f;
    status[i] = track_point(prev, next, max_level, prev_pts[i], pp, k, patch, next_pts[i], e);
    if (err != nullptr) {
      err[i] = e;
    }
  }
  return Status::kOk;
}

Status track(const Pyramid& prev, const Pyramid& next, const Point2f* prev_pts, int32_t n, const KltParams& params,
             Point2f* next_pts, PointStatus* status, float* err) {
  if (!prev.built() || !next.built()) {
    return Status::kPyramidNotBuilt;
  }
  if (prev.width() != next.width() || prev.height() != next.height()) {
    return Status::kSizeMismatch;
  }
  // The pyramids' levels and borders were decided for their window: a smaller one fits in them (as
  // OpenCV's calcOpticalFlowPyrLK takes pyramids built for a window at least its own), a larger not.
  if (params.win > prev.win() || params.win > next.win()) {
    return Status::kBadParameter;
  }
  int32_t max_level = params.levels;
  if (prev.levels_above_base() < max_level) {
    max_level = prev.levels_above_base();
  }
  if (next.levels_above_base() < max_level) {
    max_level = next.levels_above_base();
  }
  LevelView pv[kMaxPyramidLevels];
  LevelView nv[kMaxPyramidLevels];
  for (int32_t l = 0; l <= max_level; ++l) {
    pv[l] = prev.level(l);
    nv[l] = next.level(l);
  }
  return track_levels(pv, nv, max_level, prev_pts, n, params, next_pts, status, err);
}

}  // namespace imitfilm::klt
