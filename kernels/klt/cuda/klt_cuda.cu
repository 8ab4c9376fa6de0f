// CUDA path of the KLT tracker. Device code stays within what CUDA 10.2 (JetPack on the TX2)
// accepts: C++14, no CUDA 11 intrinsics.
#include "kernels/klt/cuda/klt_cuda.hpp"

#include <cuda_runtime.h>

#include <cstring>

#include "kernels/klt/lk_point.hpp"
#include "kernels/klt/tracker.hpp"

namespace imitfilm {
namespace klt {
namespace {

__device__ inline int32_t descale_d(int32_t v, int32_t n) { return (v + (1 << (n - 1))) >> n; }

// Device copies of the scalar reference loops (lk_scalar.cpp): integer arithmetic, exact sums.
struct DeviceKernels {
  __device__ PatchSums extract(const LevelView& lv, int32_t x0, int32_t y0, const Weights& w, int32_t win,
                               Patch& patch) const {
    PatchSums s{0, 0, 0};
    const int32_t st = lv.stride;
    for (int32_t y = 0; y < win; ++y) {
      const ptrdiff_t o = static_cast<ptrdiff_t>(y0 + y) * st + x0;
      const uint8_t* src = lv.img + o;
      const int16_t* dx = lv.dx + o;
      const int16_t* dy = lv.dy + o;
      for (int32_t x = 0; x < win; ++x) {
        const int32_t iv = descale_d(src[x] * w.w00 + src[x + 1] * w.w01 + src[x + st] * w.w10 + src[x + st + 1] * w.w11, kImgShift);
        const int32_t xv = descale_d(dx[x] * w.w00 + dx[x + 1] * w.w01 + dx[x + st] * w.w10 + dx[x + st + 1] * w.w11, kDerivShift);
        const int32_t yv = descale_d(dy[x] * w.w00 + dy[x + 1] * w.w01 + dy[x + st] * w.w10 + dy[x + st + 1] * w.w11, kDerivShift);
        patch.i[y][x] = static_cast<int16_t>(iv);
        patch.ix[y][x] = static_cast<int16_t>(xv);
        patch.iy[y][x] = static_cast<int16_t>(yv);
        s.a11 += xv * xv;
        s.a12 += xv * yv;
        s.a22 += yv * yv;
      }
    }
    return s;
  }
  __device__ void iterate(const LevelView& lv, int32_t x0, int32_t y0, const Weights& w, int32_t win,
                          const Patch& patch, int64_t b[2]) const {
    int64_t b1 = 0;
    int64_t b2 = 0;
    const int32_t st = lv.stride;
    for (int32_t y = 0; y < win; ++y) {
      const uint8_t* j = lv.img + static_cast<ptrdiff_t>(y0 + y) * st + x0;
      for (int32_t x = 0; x < win; ++x) {
        const int32_t d = descale_d(j[x] * w.w00 + j[x + 1] * w.w01 + j[x + st] * w.w10 + j[x + st + 1] * w.w11, kImgShift) -
                          patch.i[y][x];
        b1 += d * patch.ix[y][x];
        b2 += d * patch.iy[y][x];
      }
    }
    b[0] = b1;
    b[1] = b2;
  }
  __device__ int64_t error(const LevelView& lv, int32_t x0, int32_t y0, const Weights& w, int32_t win,
                           const Patch& patch) const {
    int64_t e = 0;
    const int32_t st = lv.stride;
    for (int32_t y = 0; y < win; ++y) {
      const uint8_t* j = lv.img + static_cast<ptrdiff_t>(y0 + y) * st + x0;
      for (int32_t x = 0; x < win; ++x) {
        const int32_t d = descale_d(j[x] * w.w00 + j[x + 1] * w.w01 + j[x + st] * w.w10 + j[x + st + 1] * w.w11, kImgShift) -
                          patch.i[y][x];
        e += d < 0 ? -d : d;
      }
    }
    return e;
  }
};

struct DeviceLevels {
  LevelView prev[kMaxPyramidLevels];
  LevelView next[kMaxPyramidLevels];
};

struct DevicePoint {
  Point2f out;
  float err;
  uint32_t status;
};

__global__ void track_kernel(DeviceLevels lv, int32_t max_level, const Point2f* in, DevicePoint* out, int32_t n,
                             PointParams prm) {
  const int32_t i = static_cast<int32_t>(blockIdx.x * blockDim.x + threadIdx.x);
  if (i >= n) {
    return;
  }
  Patch patch;
  DeviceKernels k;
  Point2f p;
  float e = 0.0f;
  const PointStatus s = track_point(lv.prev, lv.next, max_level, in[i], prm, k, patch, p, e);
  out[i].out = p;
  out[i].err = e;
  out[i].status = static_cast<uint32_t>(s);
}

constexpr size_t kPlaneBytes = Pyramid::kCapacity;
// Layout of d_planes_: for pyramid q (0 prev, 1 next): image (kCapacity bytes), dx, dy (2 bytes each).
constexpr size_t kPyramidBytes = kPlaneBytes * 5;

// Copies one level's padded planes and returns the device view of it.
bool upload_level(const LevelView& h, uint8_t* d_img, int16_t* d_dx, int16_t* d_dy, size_t off, LevelView& d) {
  const size_t pad = static_cast<size_t>(kBorder) * static_cast<size_t>(h.stride) + kBorder;
  const size_t count = static_cast<size_t>(h.stride) * static_cast<size_t>(h.height + 2 * kBorder);
  if (cudaMemcpy(d_img + off, h.img - pad, count, cudaMemcpyHostToDevice) != cudaSuccess ||
      cudaMemcpy(d_dx + off, h.dx - pad, count * 2, cudaMemcpyHostToDevice) != cudaSuccess ||
      cudaMemcpy(d_dy + off, h.dy - pad, count * 2, cudaMemcpyHostToDevice) != cudaSuccess) {
    return false;
  }
  d = LevelView{d_img + off + pad, d_dx + off + pad, d_dy + off + pad, h.width, h.height, h.stride};
  return true;
}

}  // namespace

bool cuda_device_available() {
  int count = 0;
  return cudaGetDeviceCount(&count) == cudaSuccess && count > 0;
}

CudaTracker::~CudaTracker() {
  if (d_planes_ != nullptr) {
    cudaFree(d_planes_);
  }
  if (d_points_ != nullptr) {
    cudaFree(d_points_);
  }
}

Status CudaTracker::init() {
  if (ready_) {
    return Status::kOk;
  }
  if (!cuda_device_available()) {
    return Status::kPathUnavailable;
  }
  if (cudaMalloc(&d_planes_, 2 * kPyramidBytes) != cudaSuccess ||
      cudaMalloc(&d_points_, static_cast<size_t>(kMaxPoints) * (sizeof(Point2f) + sizeof(DevicePoint))) != cudaSuccess) {
    return Status::kPathUnavailable;
  }
  ready_ = true;
  return Status::kOk;
}

Status CudaTracker::track(const Pyramid& prev, const Pyramid& next, const Point2f* prev_pts, int32_t n,
                          const KltParams& params, Point2f* next_pts, PointStatus* status, float* err) {
  if (!ready_) {
    return Status::kPathUnavailable;
  }
  const Status v = validate(params);
  if (v != Status::kOk) {
    return v;
  }
  if (!prev.built() || !next.built()) {
    return Status::kPyramidNotBuilt;
  }
  if (prev.width() != next.width() || prev.height() != next.height()) {
    return Status::kSizeMismatch;
  }
  if (params.win > prev.win() || params.win > next.win()) {  // as the CPU paths (tracker.cpp)
    return Status::kBadParameter;
  }
  if (n < 0 || n > kMaxPoints) {
    return Status::kTooManyPoints;
  }
  if (n == 0) {
    return Status::kOk;
  }
  int32_t max_level = params.levels;
  max_level = prev.levels_above_base() < max_level ? prev.levels_above_base() : max_level;
  max_level = next.levels_above_base() < max_level ? next.levels_above_base() : max_level;
  DeviceLevels dl;
  for (int32_t q = 0; q < 2; ++q) {
    uint8_t* base = static_cast<uint8_t*>(d_planes_) + static_cast<size_t>(q) * kPyramidBytes;
    uint8_t* d_img = base;
    int16_t* d_dx = reinterpret_cast<int16_t*>(base + kPlaneBytes);
    int16_t* d_dy = reinterpret_cast<int16_t*>(base + 3 * kPlaneBytes);
    const Pyramid& pyr = q == 0 ? prev : next;
    size_t off = 0;
    for (int32_t l = 0; l <= max_level; ++l) {
      const LevelView h = pyr.level(l);
      LevelView& d = q == 0 ? dl.prev[l] : dl.next[l];
      if (!upload_level(h, d_img, d_dx, d_dy, off, d)) {
        return Status::kPathUnavailable;
      }
      off += static_cast<size_t>(h.stride) * static_cast<size_t>(h.height + 2 * kBorder);
    }
  }
  Point2f* d_in = static_cast<Point2f*>(d_points_);
  DevicePoint* d_out = reinterpret_cast<DevicePoint*>(d_in + kMaxPoints);
  if (cudaMemcpy(d_in, prev_pts, static_cast<size_t>(n) * sizeof(Point2f), cudaMemcpyHostToDevice) != cudaSuccess) {
    return Status::kPathUnavailable;
  }
  const PointParams pp{params.win, params.max_iters, params.eps * params.eps, params.min_eig, params.check_in_image};
  const int32_t threads = 64;
  track_kernel<<<(n + threads - 1) / threads, threads>>>(dl, max_level, d_in, d_out, n, pp);
  if (cudaGetLastError() != cudaSuccess || cudaDeviceSynchronize() != cudaSuccess) {
    return Status::kPathUnavailable;
  }
  DevicePoint host[256];
  for (int32_t i0 = 0; i0 < n; i0 += 256) {
    const int32_t m = n - i0 < 256 ? n - i0 : 256;
    if (cudaMemcpy(host, d_out + i0, static_cast<size_t>(m) * sizeof(DevicePoint), cudaMemcpyDeviceToHost) != cudaSuccess) {
      return Status::kPathUnavailable;
    }
    for (int32_t j = 0; j < m; ++j) {
      next_pts[i0 + j] = host[j].out;
      status[i0 + j] = static_cast<PointStatus>(host[j].status);
      if (err != nullptr) {
        err[i0 + j] = host[j].err;
      }
    }
  }
  return Status::kOk;
}

}  // namespace klt
}  // namespace imitfilm
