#include "boards/tools/probe.hpp"

#include <time.h>

#include <algorithm>
#include <array>
#include <cstring>

#include "boards/common/work_bounds.hpp"
#include "hal/camera/luma.hpp"
#include "hal/dji/frame.hpp"
#include "hal/dji/parser.hpp"
#include "kernels/klt/pyramid.hpp"
#include "kernels/klt/tracker.hpp"
#include "kernels/klt/tracks.hpp"
#include "kernels/qnn/fc.hpp"
#include "kernels/qnn/lstm.hpp"
#include "kernels/qnn/path.hpp"

namespace imitfilm::boards::probe {
namespace {

constexpr int kMaxReps = 101;
constexpr int32_t kW = static_cast<int32_t>(work::kFrameWidth);
constexpr int32_t kH = static_cast<int32_t>(work::kFrameHeight);

// CPU time of this thread: on a shared build machine other processes' time slices do not count
// (a task's cost is what is being estimated; deadlines are the RTA's business).
double now_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

// Deterministic pseudo-random numbers (xorshift32): the same synthetic scene on every machine.
struct Rng {
  std::uint32_t s;
  std::uint32_t next() {
    s ^= s << 13;
    s ^= s >> 17;
    s ^= s << 5;
    return s;
  }
  int32_t uniform(int32_t lo, int32_t hi) { return lo + static_cast<int32_t>(next() % static_cast<std::uint32_t>(hi - lo)); }
};

struct Frames {
  std::array<std::uint8_t, work::kFramePixels> prev{};
  std::array<std::uint8_t, work::kFramePixels> next{};
  std::array<std::uint8_t, work::kFramePixels> tmp{};
  std::array<std::uint8_t, 2 * work::kFramePixels> yuyv{};
  bool made = false;
};
Frames g_frames;
klt::Pyramid g_prev_pyr;
klt::Pyramid g_next_pyr;
klt::TrackManager g_tracks;

// A textured VGA frame (many small filled rectangles of random grey on grey, 3x3 box-blurred) and the next frame:
// the same scene moved by (3.5, -2.0) px and scaled by 1.01 about the centre (bilinear), like a
// small camera motion between two 4 Hz frames.
void make_frames() {
  if (g_frames.made) return;
  // Dense enough in corners that every 80 x 60 px cell seeds its 16 background tracks.
  constexpr int kRects = 4000;
  constexpr int32_t kMaxRectPx = 24;
  Frames& f = g_frames;
  f.tmp.fill(128);
  Rng rng{0x1234567u};
  for (int i = 0; i < kRects; ++i) {
    const int32_t x0 = rng.uniform(0, kW), y0 = rng.uniform(0, kH);
    const int32_t w = rng.uniform(4, kMaxRectPx), h = rng.uniform(4, kMaxRectPx);
    const auto g = static_cast<std::uint8_t>(rng.uniform(0, 256));
    for (int32_t y = y0; y < std::min(kH, y0 + h); ++y) {
      for (int32_t x = x0; x < std::min(kW, x0 + w); ++x) f.tmp[static_cast<std::size_t>(y * kW + x)] = g;
    }
  }
  for (int32_t y = 0; y < kH; ++y) {
    for (int32_t x = 0; x < kW; ++x) {
      int32_t sum = 0;
      for (int32_t dy = -1; dy <= 1; ++dy) {
        for (int32_t dx = -1; dx <= 1; ++dx) {
          const int32_t yy = std::clamp(y + dy, 0, kH - 1), xx = std::clamp(x + dx, 0, kW - 1);
          sum += f.tmp[static_cast<std::size_t>(yy * kW + xx)];
        }
      }
      f.prev[static_cast<std::size_t>(y * kW + x)] = static_cast<std::uint8_t>((sum + 4) / 9);
    }
  }
  const float s = 1.01f, tx = 3.5f, ty = -2.0f, cx = 320.0f, cy = 240.0f;
  for (int32_t y = 0; y < kH; ++y) {
    for (int32_t x = 0; x < kW; ++x) {
      // Inverse map: where in prev does next(x, y) come from.
      const float sx = std::clamp((static_cast<float>(x) - tx - cx) / s + cx, 0.0f, static_cast<float>(kW - 2));
      const float sy = std::clamp((static_cast<float>(y) - ty - cy) / s + cy, 0.0f, static_cast<float>(kH - 2));
      const auto ix = static_cast<int32_t>(sx), iy = static_cast<int32_t>(sy);
      const float ax = sx - static_cast<float>(ix), ay = sy - static_cast<float>(iy);
      const auto at = [&](int32_t xx, int32_t yy) { return static_cast<float>(f.prev[static_cast<std::size_t>(yy * kW + xx)]); };
      const float v = (1 - ay) * ((1 - ax) * at(ix, iy) + ax * at(ix + 1, iy)) + ay * ((1 - ax) * at(ix, iy + 1) + ax * at(ix + 1, iy + 1));
      f.next[static_cast<std::size_t>(y * kW + x)] = static_cast<std::uint8_t>(std::clamp(v + 0.5f, 0.0f, 255.0f));
    }
  }
  // YUYV as a capture device delivers it: Y0 U Y1 V.
  for (std::size_t i = 0; i < work::kFramePixels; ++i) {
    f.yuyv[2 * i] = f.next[i];
    f.yuyv[2 * i + 1] = 128;
  }
  g_frames.made = true;
}

klt::ImageView view(const std::array<std::uint8_t, work::kFramePixels>& img) { return klt::ImageView{img.data(), kW, kH, kW}; }

klt::KltParams klt_params() {
  klt::KltParams p;  // window 21, 3 levels, 30 iterations, eps 0.01: the pipeline's parameters
  // The 128-bit path on x86 (the TX2's NEON is 128-bit too); NEON or scalar elsewhere.
  p.path = klt::path_available(klt::Path::kSse41) ? klt::Path::kSse41 : klt::Path::kAuto;
  return p;
}
const char* klt_path_name() { return klt::to_string(klt::path_available(klt::Path::kSse41) ? klt::Path::kSse41 : klt::best_path()); }

qnn::Path qnn_path() { return qnn::path_available(qnn::Path::kSse41) ? qnn::Path::kSse41 : qnn::best_path(); }
const char* qnn_path_name() {
  switch (qnn_path()) {
    case qnn::Path::kScalar: return "scalar";
    case qnn::Path::kSse41: return "sse4.1";
    case qnn::Path::kAvx2: return "avx2";
    case qnn::Path::kAvxVnni: return "avx-vnni";
    case qnn::Path::kNeon: return "neon";
    case qnn::Path::kCuda: return "cuda";
  }
  return "?";
}

// Runs `job` reps times (after one warm-up run) and fills median and max.
template <typename Prepare, typename Job>
void time_reps(int reps, Measurement& m, Prepare prepare, Job job) {
  std::array<double, kMaxReps> t{};
  const int n = std::clamp(reps, 1, kMaxReps);
  prepare();
  job();
  for (int i = 0; i < n; ++i) {
    prepare();
    const double t0 = now_us();
    job();
    t[static_cast<std::size_t>(i)] = now_us() - t0;
  }
  std::sort(t.begin(), t.begin() + n);
  m.median_us = t[static_cast<std::size_t>(n / 2)];
  m.max_us = t[static_cast<std::size_t>(n - 1)];
  m.measured = true;
}

// Synthetic int8 weights in [-127, 127] and valid requantisation parameters: the timing does not
// depend on the values (the kernels have no data-dependent branches in their inner loops).
template <std::size_t N>
void fill_weights(std::array<std::int8_t, N>& w, std::uint32_t seed) {
  Rng rng{seed};
  for (auto& v : w) v = static_cast<std::int8_t>(rng.uniform(-127, 128));
}

Measurement measure_dji(int reps) {
  Measurement m;
  m.what = "hal::dji StreamParser: 460 B of setpoint frames (rx and tx bound)";
  m.path = "scalar";
  static std::array<std::uint8_t, work::kDjiLink> bytes{};
  std::size_t n = 0;
  std::uint16_t seq = 0;
  const std::uint8_t payload[17] = {0x48, 0, 0, 0x80, 0x3f};
  for (int guard = 0; guard < 64; ++guard) {
    std::size_t size = 0;
    if (hal::dji::encode_command(hal::dji::FrameHeader{0, false, seq++}, 0x01, 0x03, payload, sizeof payload,
                                 bytes.data() + n, bytes.size() - n, size) != hal::dji::Status::kOk) {
      break;
    }
    n += size;
  }
  static hal::dji::StreamParser parser;
  std::uint32_t frames = 0;
  time_reps(reps, m, [] { parser.reset(); },
            [&] {
              frames = 0;
              std::size_t fed = 0;
              for (int guard = 0; guard < 64 && fed < n; ++guard) {
                fed += parser.feed(bytes.data() + fed, n - fed);
                hal::dji::ParseEvent ev;
                for (int e = 0; e < 64 && parser.next(ev); ++e) frames += ev.kind == hal::dji::ParseEvent::Kind::kFrame;
              }
            });
  m.work_done = static_cast<std::uint32_t>(frames == 0 ? 0 : n);
  return m;
}

Measurement measure_camera_frame(int reps) {
  Measurement m;
  m.what = "YUYV->luma + pyramid (3 levels, derivatives); V4L2 dequeue not included";
  m.path = "scalar (auto-vectorised)";
  make_frames();
  static std::array<std::uint8_t, work::kFramePixels> luma{};
  bool ok = true;
  time_reps(reps, m, [] {},
            [&] {
              ok = hal::camera::to_luma(hal::camera::PixelFormat::kYuyv, g_frames.yuyv.data(), g_frames.yuyv.size(),
                                        2 * work::kFrameWidth, work::kFrameWidth, work::kFrameHeight, luma.data()) &&
                   g_next_pyr.build(klt::ImageView{luma.data(), kW, kH, kW}, 3, 21) == klt::Status::kOk;
            });
  m.work_done = ok ? work::kCameraFrame : 0;
  return m;
}

Measurement measure_klt_motion_field(int reps) {
  Measurement m;
  m.what = "klt::TrackManager::step: 1024 tracks fwd+bwd, checks, motion field, refill";
  m.path = klt_path_name();
  make_frames();
  const klt::KltParams prm = klt_params();
  g_prev_pyr.build(view(g_frames.prev), 3, prm.win);
  g_next_pyr.build(view(g_frames.next), 3, prm.win);
  klt::TrackConfig cfg;  // 16 per cell: 1024 tracks
  g_tracks.configure(cfg);
  klt::MotionField field;
  std::int32_t tracks = 0;
  bool ok = true;
  time_reps(reps, m,
            [&] {
              ok = g_tracks.reset(g_prev_pyr, klt::SubjectBox{}) == klt::Status::kOk;
              tracks = g_tracks.size();
            },
            [&] { ok = ok && g_tracks.step(g_prev_pyr, g_next_pyr, klt::SubjectBox{}, prm, 0.25f, field) == klt::Status::kOk; });
  m.work_done = ok ? static_cast<std::uint32_t>(2 * tracks) : 0;
  return m;
}

Measurement measure_subject_track(int reps) {
  Measurement m;
  m.what = "klt::track of a 12x12 box grid fwd+bwd (median-flow bookkeeping not included)";
  m.path = klt_path_name();
  make_frames();
  const klt::KltParams prm = klt_params();
  g_prev_pyr.build(view(g_frames.prev), 3, prm.win);
  g_next_pyr.build(view(g_frames.next), 3, prm.win);
  static std::array<klt::Point2f, work::kSubjectPoints> p0{}, p1{}, pb{};
  static std::array<klt::PointStatus, work::kSubjectPoints> s1{}, sb{};
  static std::array<float, work::kSubjectPoints> e1{};
  // A 12 x 12 grid in a 120 x 200 px box around the image centre (a person at a few metres).
  for (std::size_t i = 0; i < p0.size(); ++i) {
    p0[i] = klt::Point2f{270.0f + 10.0f * static_cast<float>(i % 12), 140.0f + 17.0f * static_cast<float>(i / 12)};
  }
  bool ok = true;
  constexpr auto n = static_cast<int32_t>(work::kSubjectPoints);
  time_reps(reps, m, [] {},
            [&] {
              ok = klt::track(g_prev_pyr, g_next_pyr, p0.data(), n, prm, p1.data(), s1.data(), e1.data()) == klt::Status::kOk &&
                   klt::track(g_next_pyr, g_prev_pyr, p1.data(), n, prm, pb.data(), sb.data(), nullptr) == klt::Status::kOk;
            });
  m.work_done = ok ? work::kSubjectTrack : 0;
  return m;
}

// One LSTM with synthetic weights on caller-provided static buffers.
template <std::size_t kIn, std::size_t kHidden>
struct LstmRig {
  qnn::LstmBuffers<kIn, kHidden> buf;
  std::array<std::int8_t, 4 * kHidden * kIn> wx{};
  std::array<std::int8_t, 4 * kHidden * kHidden> wh{};
  std::array<std::int32_t, 4 * kHidden> bias{}, mult{}, expo{};
  std::array<std::int8_t, work::kSnippetSteps * kIn> xs{};
  qnn::Lstm lstm;

  bool configure(std::uint32_t seed) {
    fill_weights(wx, seed);
    fill_weights(wh, seed + 1);
    fill_weights(xs, seed + 2);
    mult.fill(1 << 30);  // real multiplier 2^-9: keeps the Q3.12 gates in range
    expo.fill(-8);
    qnn::LstmParams p;
    p.in = kIn;
    p.hidden = kHidden;
    p.input_weights = wx.data();
    p.bias = bias.data();
    p.input_multiplier = mult.data();
    p.input_exponent = expo.data();
    p.recurrent_weights = wh.data();
    p.recurrent_multiplier = mult.data();
    p.recurrent_exponent = expo.data();
    p.cell_shift = 11;
    p.hidden_multiplier = 1 << 30;
    p.hidden_exponent = -22;
    return lstm.configure(p, buf.memory(), qnn_path()) == qnn::Status::kOk;
  }
  bool run() {
    lstm.reset();
    return lstm.run_sequence(xs.data(), work::kSnippetSteps, kIn, nullptr) == qnn::Status::kOk;
  }
};

Measurement measure_snippet_embed(int reps) {
  Measurement m;
  m.what = "qnn::Lstm 128->64 and 6->32, 8 steps each, synthetic int8 weights";
  m.path = qnn_path_name();
  static LstmRig<work::kBgLstmIn, work::kBgLstmHidden> bg;
  static LstmRig<work::kFgLstmIn, work::kFgLstmHidden> fg;
  bool ok = bg.configure(11) && fg.configure(21);
  if (!ok) {
    m.what = "qnn::Lstm configure refused the synthetic parameters";
    return m;
  }
  time_reps(reps, m, [] {}, [&] { ok = bg.run() && fg.run(); });
  m.work_done = ok ? work::kSnippetEncoders : 0;  // the encoders; the live style's share is priced at the same cost per MAC
  return m;
}

template <std::size_t kIn, std::size_t kOut>
struct FcRig {
  qnn::FcBuffers<kIn, kOut> buf;
  std::array<std::int8_t, kOut * kIn> w{};
  std::array<std::int32_t, kOut> mult{}, expo{};
  qnn::FullyConnected fc;
  bool configure(std::uint32_t seed) {
    fill_weights(w, seed);
    mult.fill(1 << 30);
    expo.fill(-10);
    qnn::FcParams p;
    p.in = kIn;
    p.out = kOut;
    p.weights = w.data();
    p.multiplier = mult.data();
    p.exponent = expo.data();
    p.relu = true;
    return fc.configure(p, buf.memory(), qnn_path()) == qnn::Status::kOk;
  }
};

Measurement measure_action_network(int reps) {
  Measurement m;
  m.what = "qnn::FullyConnected 192->128->64 and 71->64->7, synthetic int8 weights";
  m.path = qnn_path_name();
  static FcRig<192, 128> l1;
  static FcRig<128, 64> l2;
  static FcRig<71, 64> l3;
  static FcRig<64, 7> l4;
  static std::array<std::int8_t, 192> x{};
  static std::array<std::int8_t, 128> y1{};
  static std::array<std::int8_t, 71> y2{};  // context (64) + current action (7)
  static std::array<std::int8_t, 64> y3{};
  static std::array<std::int8_t, 7> y4{};
  fill_weights(x, 31);
  bool ok = l1.configure(41) && l2.configure(42) && l3.configure(43) && l4.configure(44);
  if (!ok) {
    m.what = "qnn::FullyConnected configure refused the synthetic parameters";
    return m;
  }
  time_reps(reps, m, [] {},
            [&] {
              ok = l1.fc.run(x.data(), y1.data()) == qnn::Status::kOk && l2.fc.run(y1.data(), y2.data()) == qnn::Status::kOk &&
                   l3.fc.run(y2.data(), y3.data()) == qnn::Status::kOk && l4.fc.run(y3.data(), y4.data()) == qnn::Status::kOk;
            });
  m.work_done = ok ? work::kActionNetwork : 0;
  return m;
}

}  // namespace

Measurement measure(std::size_t task, int reps) {
  switch (task) {
    case kDjiLinkTask: return measure_dji(reps);
    case kCameraFrameTask: return measure_camera_frame(reps);
    case kKltMotionFieldTask: return measure_klt_motion_field(reps);
    case kSubjectTrackTask: return measure_subject_track(reps);
    case kSnippetEmbedTask: return measure_snippet_embed(reps);
    case kActionNetworkTask: return measure_action_network(reps);
    default: break;
  }
  Measurement m;
  m.what = "not measured: the task's code is not there yet";
  return m;
}

}  // namespace imitfilm::boards::probe
