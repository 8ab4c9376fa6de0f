#include "boards/tools/probe.hpp"

#include <fcntl.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>

#include "boards/common/work_bounds.hpp"
#include "film/app/film_app.hpp"
#include "film/app/shot_planner.hpp"
#include "hal/camera/luma.hpp"
#include "hal/can/dronecan/messages.hpp"
#include "hal/can/dronecan/transfer.hpp"
#include "hal/dji/frame.hpp"
#include "hal/dji/parser.hpp"
#include "hal/dji/wire.hpp"
#include "kernels/klt/pyramid.hpp"
#include "kernels/klt/tracker.hpp"
#include "kernels/klt/tracks.hpp"
#include "kernels/qnn/fc.hpp"
#include "kernels/qnn/lstm.hpp"
#include "kernels/qnn/path.hpp"
#include "rt/det_math.hpp"
#include "rt/log_writer.hpp"
#include "rt/virtual_executor.hpp"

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

// For jobs far shorter than the clock's resolution and call overhead (the control and health
// tasks: well under a microsecond): each repetition times `inner` consecutive jobs, `job(i)` for
// i = 0..inner-1, and median and max are per job (the repetition's time / inner).
template <typename Prepare, typename Job>
void time_batches(int reps, int inner, Measurement& m, Prepare prepare, Job job) {
  std::array<double, kMaxReps> t{};
  const int n = std::clamp(reps, 1, kMaxReps);
  prepare();
  for (int k = 0; k < inner; ++k) job(k);
  for (int i = 0; i < n; ++i) {
    prepare();
    const double t0 = now_us();
    for (int k = 0; k < inner; ++k) job(k);
    t[static_cast<std::size_t>(i)] = (now_us() - t0) / static_cast<double>(inner);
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

// --- the flight-core tasks of film/app (control, link CAN, camera motion, health) ---------------
// These probes call the functions the tasks call, on inputs built here, not a whole FilmApp (which
// needs models, a style file and devices). Each job's work is counted as the task counts it in its
// ctx.add_work() (film/app/*.cpp), so the sheet's per-unit figure is the task's own unit.

namespace fa = film::app;

// A real flight-log ring for the tasks that emit records (safety_supervisor, camera_motion,
// health): rt::LiveRecordPort -> FlightLogWriter::append_channel (CRC, digest, ring copy), as the
// executors record a job's outputs. Drained (untimed) before every repetition.
struct LogRig {
  static constexpr std::size_t kRingBytes = 1u << 18;
  std::array<std::uint8_t, kRingBytes> ring_storage{};
  std::array<std::uint8_t, 2 * kRingBytes> sink_storage{};
  rt::MemorySink sink{sink_storage.data(), sink_storage.size()};
  rt::LogRing ring;
  rt::FlightLogWriter log;
  rt::LiveRecordPort port;
  bool ok = false;
  bool open() {
    if (ok) return true;
    ring.init(ring_storage.data(), ring_storage.size());
    ok = log.open(sink, "budget-probe") == rt::LogWriteStatus::kOk && log.add_ring(ring) == rt::LogWriteStatus::kOk;
    port.bind(&log, 0);
    return ok;
  }
  void drain() {
    sink.clear();
    log.drain();
  }
  rt::TaskContext context(std::size_t task) {
    rt::TaskContext c;
    c.task_id = static_cast<std::uint16_t>(task);
    c.group = kTaskDefs[task].group;
    c.port = &port;
    return c;
  }
};
LogRig g_log;

// Jobs per timed repetition, so that one repetition takes some 50-400 us here and the clock's own
// cost (CLOCK_THREAD_CPUTIME_ID is a system call, a few hundred ns in a VM) is below a nanosecond
// per job. The emitting tasks' records of one repetition must fit the log ring (checked: a dropped
// record zeroes work_done).
constexpr int kInnerTracking = 4096;
constexpr int kInnerEstimate = 2048;
constexpr int kInnerSafety = 1024;
constexpr int kInnerHealth = 1024;
constexpr int kInnerCan = 8;
constexpr int kInnerVision = 256;

// The sheet prints microseconds with one decimal, too coarse for the sub-microsecond jobs: their
// `what` line adds the median per job and per work unit in nanoseconds. One static buffer per task.
void with_ns(Measurement& m, std::size_t task, const char* what) {
  static char text[kTaskCount][224];
  char* out = text[task < kTaskCount ? task : 0];
  if (m.measured && m.work_done > 0) {
    std::snprintf(out, sizeof text[0], "%s; median %.0f ns/job, %.2f ns/unit (%s)", what, m.median_us * 1e3,
                  m.median_us * 1e3 / static_cast<double>(m.work_done), kTaskDefs[task].unit);
  } else {
    std::snprintf(out, sizeof text[0], "%s", what);
  }
  m.what = out;
}

// can_link: one tick's worth of frames at the bus bound (work::kCanLink = 133), all of them
// rangefinder measurements (uavcan.equipment.range_sensor.Measurement, 15 bytes: three frames a
// transfer, the CRC'd multi-frame path), reassembled and decoded as CanLinkTask::run does. SocketCAN
// hands over one frame per recvmsg() system call; here each frame comes through a non-blocking pipe,
// one read() per frame, so the per-frame system call is in the figure (the CAN stack's own work and
// the timestamp control message are not).
Measurement measure_can_link(int reps) {
  namespace dc = hal::can::dronecan;
  Measurement m;
  m.what = "133 frames: read() each from a pipe (stands in for recvmsg on the CAN socket) + Reassembler::accept + decode(RangeMeasurement)";
  m.path = "scalar";
  constexpr std::size_t kFrames = work::kCanLink;
  static std::array<hal::can::CanFrame, kFrames + dc::kMaxFramesPerTransfer> frames{};
  std::size_t n = 0;
  std::uint8_t tid = 0;
  for (int guard = 0; guard < 64 && n < kFrames; ++guard) {
    dc::RangeMeasurement r;
    r.timestamp_usec = 1'000'000u + 10'000u * static_cast<std::uint64_t>(guard);
    r.sensor_id = 1;
    r.sensor_type = dc::RangeMeasurement::kSensorLidar;
    r.reading_type = dc::RangeMeasurement::kReadingValidRange;
    r.field_of_view_rad = 0.05f;
    r.range_m = 4.0f + 0.01f * static_cast<float>(guard);
    std::uint8_t payload[32];
    std::size_t len = 0;
    if (dc::encode(r, payload, sizeof payload, len) != dc::MsgStatus::kOk) break;
    dc::TransferId id;
    id.data_type_id = dc::kRangeMeasurementType.id;
    id.source_node = 20;
    std::size_t nf = 0;
    if (dc::encode_transfer(id, tid, dc::kRangeMeasurementType.signature, payload, len, frames.data() + n,
                            frames.size() - n, nf) != dc::TransferStatus::kComplete) {
      break;
    }
    for (std::size_t i = 0; i < nf; ++i) frames[n + i].timestamp_us = 1'000'000u + 75u * (n + i);
    n += nf;
    tid = dc::next_transfer_id(tid);
  }
  if (n < kFrames) {
    m.what = "can_link: the synthetic DroneCAN frames did not encode";
    return m;
  }
  static int fds[2] = {-1, -1};
  if (fds[0] < 0 && pipe2(fds, O_NONBLOCK | O_CLOEXEC) != 0) {
    m.what = "can_link: pipe2() failed, no frame source";
    return m;
  }
  static_assert(kInnerCan * kFrames * sizeof(hal::can::CanFrame) <= 65536, "a batch must fit a default pipe buffer");
  static dc::Reassembler reassembler(dc::known_signature);
  static fa::RangeSnapshot range;
  std::uint32_t units = 0;
  bool fed = true;
  time_batches(reps, kInnerCan, m,
               [&] {
                 reassembler = dc::Reassembler(dc::known_signature);
                 for (int b = 0; b < kInnerCan; ++b) {
                   const auto bytes = static_cast<ssize_t>(kFrames * sizeof(hal::can::CanFrame));
                   fed = fed && write(fds[1], frames.data(), static_cast<std::size_t>(bytes)) == bytes;
                 }
               },
               [&](int) {
                 // CanLinkTask::run's loop; the pipe's read() in place of SocketCanBus::receive's recvmsg().
                 std::uint32_t k = 0;
                 range.measurements = 0;
                 for (; k < kFrames; ++k) {
                   hal::can::CanFrame f;
                   if (read(fds[0], &f, sizeof f) != static_cast<ssize_t>(sizeof f)) break;
                   ++range.frames;
                   dc::Transfer t;
                   if (reassembler.accept(f, t) != dc::TransferStatus::kComplete) continue;
                   if (t.id.data_type_id != 1050) continue;
                   dc::RangeMeasurement r;
                   if (dc::decode(t.payload, t.length, r) != dc::MsgStatus::kOk) continue;
                   ++range.measurements;
                   if (r.reading_type == dc::RangeMeasurement::kReadingValidRange && film::finite(r.range_m) &&
                       r.range_m > 0.0f) {
                     range.valid = true;
                     range.range_m = r.range_m;
                   }
                 }
                 units = k + 1 > kFrames ? static_cast<std::uint32_t>(kFrames) : k + 1;  // as the task counts
               });
  // 44 complete transfers per job, or the reassembly path was not the one timed.
  m.work_done = fed && range.measurements == kFrames / 3 ? units : 0;
  if (m.work_done == 0) m.what = "can_link: the synthetic frames did not reassemble into measurements";
  with_ns(m, kCanLinkTask, m.what);
  return m;
}

// state_estimate: film::app::update_estimate (the task's own step) on telemetry snapshots with every
// item present (lat/lon -> local ENU, the quaternion's ENU yaw, the frame changes, the field copies).
// The task counts kEstimateMacs = 64 units per job.
constexpr std::uint32_t kEstimateUnitsPerJob = 64;
Measurement measure_state_estimate(int reps) {
  Measurement m;
  m.what = "film::app::update_estimate, StateEstimateTask's step (ENU fix, quaternion yaw, copies); 64 units/job";
  m.path = "scalar";
  constexpr std::size_t kSamples = 64;
  static std::array<fa::LinkSnapshot, kSamples> links{};
  Rng rng{0xC0FFEEu};
  for (std::size_t i = 0; i < kSamples; ++i) {
    fa::LinkSnapshot& l = links[i];
    hal::dji::Telemetry& t = l.telemetry;
    l.phase = fa::LinkPhase::kFlying;
    l.have_telemetry = true;
    l.seen_items = 0xFFFF;
    l.last_telemetry_ns = static_cast<rt::TimeNs>(i) * 20 * rt::kNsPerMs;
    t.latitude_rad = 0.8267 + 1e-7 * rng.uniform(-100, 100);
    t.longitude_rad = 0.1480 + 1e-7 * rng.uniform(-100, 100);
    t.height_m = 5.0f + 0.01f * static_cast<float>(rng.uniform(-50, 50));
    const double yaw = 0.01 * rng.uniform(-314, 314);
    t.q0 = static_cast<float>(rt::det::cos(yaw / 2));
    t.q3 = static_cast<float>(rt::det::sin(yaw / 2));
    t.velocity_m_s = {0.1f * static_cast<float>(rng.uniform(-20, 20)), 0.1f * static_cast<float>(rng.uniform(-20, 20)), 0.0f};
    t.angular_rate_rad_s = {0.0f, 0.0f, 0.01f * static_cast<float>(rng.uniform(-50, 50))};
    t.gimbal_pitch_deg = -20.0f;
    t.battery_percent = 80;
    t.rc_mode = 8000;
  }
  static fa::RangeSnapshot range;
  range.valid = true;
  range.range_m = 5.0f;
  static fa::DroneEstimate e;
  static fa::EstimateHome home;
  time_batches(reps, kInnerEstimate, m, [] { home = fa::EstimateHome{}; },
               [&](int k) { fa::update_estimate(links[static_cast<std::size_t>(k) % kSamples], range, home, e); });
  m.work_done = e.valid ? kEstimateUnitsPerJob : 0;
  with_ns(m, kStateEstimateTask, m.what);
  return m;
}

// tracking_control: film::track_waypoint on a waypoint a few metres off (position, yaw and gimbal
// errors all non-zero), as TrackingControlTask::run calls it; the task counts 2 units per job.
volatile double g_sink = 0;
Measurement measure_tracking_control(int reps) {
  Measurement m;
  m.what = "film::track_waypoint (velocity, yaw-rate and gimbal-rate setpoint); 2 units/job";
  m.path = "scalar";
  constexpr std::size_t kSamples = 64;
  static std::array<film::Waypoint, kSamples> wps{};
  static std::array<film::Vec3, kSamples> pos{};
  Rng rng{0xBEEFu};
  for (std::size_t i = 0; i < kSamples; ++i) {
    wps[i].position_m = film::Vec3{0.1 * rng.uniform(-50, 50), 0.1 * rng.uniform(-50, 50), 5.0 + 0.1 * rng.uniform(-10, 10)};
    wps[i].yaw_rad = 0.01 * rng.uniform(-314, 314);
    wps[i].gimbal_pitch_rad = -0.01 * rng.uniform(0, 90);
    wps[i].due_in_s = 0.5;
    wps[i].target_distance_m = 6.0;
    wps[i].moved = true;
    pos[i] = film::Vec3{0.1 * rng.uniform(-50, 50), 0.1 * rng.uniform(-50, 50), 5.0};
  }
  const film::TrackingConfig cfg{};
  double acc = 0;
  time_batches(reps, kInnerTracking, m, [] {},
               [&](int k) {
                 const std::size_t i = static_cast<std::size_t>(k) % kSamples;
                 const film::Setpoint s = film::track_waypoint(cfg, wps[i], 0.02 * static_cast<double>(k % 25), pos[i],
                                                               0.1 * static_cast<double>(k % 7), -0.2);
                 acc += s.vx_m_s + s.yaw_rate_rad_s + s.gimbal_pitch_rate_rad_s;
               });
  g_sink = acc;
  m.work_done = film::finite(acc) ? 2 : 0;
  with_ns(m, kTrackingControlTask, m.what);
  return m;
}

// safety_supervisor: film::SafetySupervisor::step in the active state with a wanted setpoint that
// trips the speed, vertical and yaw-rate limits (every limit evaluated), then the 28-byte state
// record packed and emitted into a flight-log ring, as SafetySupervisorTask::run does (the logged
// operator-button read aside); the task counts 16 units (checks) per job.
Measurement measure_safety_supervisor(int reps) {
  Measurement m;
  m.what = "film::SafetySupervisor::step (limits acting) + state record emitted to a log ring; 16 units/job";
  m.path = "scalar";
  if (!g_log.open()) {
    m.what = "safety_supervisor: the probe's flight-log ring did not open";
    return m;
  }
  static film::SafetySupervisor sup{film::SafetyLimits{}};
  rt::TaskContext ctx = g_log.context(kSafetySupervisorTask);
  film::Setpoint wanted;
  wanted.vx_m_s = 9.0;
  wanted.vy_m_s = 6.0;
  wanted.vz_m_s = 4.0;
  wanted.yaw_rate_rad_s = 2.0;
  wanted.gimbal_pitch_rate_rad_s = 0.3;
  std::uint32_t limited = 0;
  bool active = true;
  time_batches(reps, kInnerSafety, m,
               [&] {
                 g_log.drain();
                 sup.reset();
               },
               [&](int k) {
                 ctx.release_ns = static_cast<rt::TimeNs>(k + 1) * 20 * rt::kNsPerMs;
                 film::SafetyInputs in;
                 in.now_ns = ctx.release_ns;
                 in.last_telemetry_ns = ctx.release_ns - 10 * rt::kNsPerMs;
                 in.position_m = film::Vec3{1.0 + 0.01 * (k % 16), -8.0, 6.0};
                 in.velocity_m_s = film::Vec3{1.0, 0.5, 0.0};
                 in.yaw_rad = 1.2;
                 in.gimbal_pitch_rad = -0.4;
                 in.subject_visible = true;
                 in.subject_last_seen_ns = ctx.release_ns;
                 in.subject_position_m = film::Vec3{0.0, 0.0, 0.0};
                 const film::SafeCommand c = sup.step(in, wanted);
                 limited |= c.limited;
                 active = active && c.state == film::SafetyState::kActive;
                 std::uint8_t rec[28];
                 rec[0] = static_cast<std::uint8_t>(c.state);
                 rec[1] = static_cast<std::uint8_t>(c.reason);
                 rec[2] = c.send ? 1 : 0;
                 rec[3] = 0;
                 hal::dji::wire::put_u32(rec + 4, c.limited);
                 hal::dji::wire::put_f32(rec + 8, static_cast<float>(c.setpoint.vx_m_s));
                 hal::dji::wire::put_f32(rec + 12, static_cast<float>(c.setpoint.vy_m_s));
                 hal::dji::wire::put_f32(rec + 16, static_cast<float>(c.setpoint.vz_m_s));
                 hal::dji::wire::put_f32(rec + 20, static_cast<float>(c.setpoint.yaw_rate_rad_s));
                 hal::dji::wire::put_f32(rec + 24, static_cast<float>(c.setpoint.gimbal_pitch_rate_rad_s));
                 ctx.emit(rt::RecordType::kState, fa::channel::kStateSafety, rec, sizeof rec);
               });
  g_log.drain();
  // The limiting path must have been the one timed (speed limit acting, still active).
  m.work_done = active && (limited & film::kLimitSpeed) != 0 && g_log.log.dropped_records() == 0 ? work::kSafetySupervisor : 0;
  if (m.work_done == 0) m.what = "safety_supervisor: the synthetic inputs did not keep the supervisor active and limiting";
  with_ns(m, kSafetySupervisorTask, m.what);
  return m;
}

// camera_motion: CameraMotionTask::run's path with a visible subject and an action: segment
// bookkeeping, film::localise_subject of the box, SubjectKalman::update, OrientationEstimator::update,
// SubjectKalman::predict, film::app::plan_next_waypoint, the vision record emitted to a log ring.
// The task counts 2 * 864 units per job once the filter has a position.
Measurement measure_camera_motion(int reps) {
  Measurement m;
  m.what = "localise_subject + SubjectKalman + OrientationEstimator + plan_next_waypoint + vision record emitted";
  m.path = "scalar";
  if (!g_log.open()) {
    m.what = "camera_motion: the probe's flight-log ring did not open";
    return m;
  }
  static const fa::FilmConfig config{};
  static film::PlannerConfig planner{};
  planner.step_s = 0.5;  // as FilmApp
  static film::SubjectKalman filter;
  static film::OrientationEstimator orientation;
  const float raw[7] = {0.0f, -0.05f, 0.2f, 0.6f, 0.6f, 0.0f, 0.3f};
  const film::Action action = fa::sanitize_action(raw);
  rt::TaskContext ctx = g_log.context(kCameraMotionTask);
  // A subject walking across the view about 7 m ahead of a camera 6 m up, pitched 25 degrees down.
  const film::CameraPose pose{film::Vec3{0.0, -7.0, 6.0}, 1.5707963267948966, -0.45};
  bool all_localised = true;
  std::uint32_t units = 0;
  fa::VisionOutput o;
  time_batches(reps, kInnerVision, m,
               [&] {
                 g_log.drain();
                 filter.reset();
                 orientation.reset();
               },
               [&](int k) {
                 ctx.release_ns = static_cast<rt::TimeNs>(k + 1) * 250 * rt::kNsPerMs;
                 // Segment bookkeeping as the task does it (three segments of 10 s).
                 const double elapsed_s = static_cast<double>(ctx.release_ns) * 1e-9;
                 double end_s = 0.0;
                 std::size_t seg = 0;
                 for (; seg < 3; ++seg) {
                   end_s += 10.0;
                   if (elapsed_s < end_s) break;
                 }
                 o.segment = static_cast<std::uint8_t>(seg);
                 const film::SubjectBox box{300.0 + 2.0 * (k % 20), 290.0, 50.0, 130.0};
                 film::Vec3 feet{};
                 const bool have = film::localise_subject(config.intrinsics, pose, box, config.subject_height_m, feet);
                 all_localised = all_localised && have;
                 filter.update(0.25, have, feet);
                 units = 0;
                 if (filter.initialised()) {
                   units += 2 * work::kFilterStepMacs;
                   o.subject_feet_m = filter.position();
                   o.subject_velocity_m_s = filter.velocity();
                   double os = 0.0, oc = 1.0;
                   orientation.update(o.subject_velocity_m_s, o.subject_feet_m, pose.position_m, os, oc);
                   o.live_probability[0] = static_cast<float>(os);
                 }
                 film::Vec3 q = filter.predict(planner.step_s);
                 q.z += config.subject_height_m / 2.0;
                 o.waypoint = fa::plan_next_waypoint(config, planner, pose, q, &action);
                 o.action = action;
                 std::uint8_t rec[128] = {};
                 std::size_t n = 0;
                 auto f32 = [&](double v) {
                   hal::dji::wire::put_f32(rec + n, static_cast<float>(v));
                   n += 4;
                 };
                 rec[n++] = 3;
                 rec[n++] = o.segment;
                 rec[n++] = 0;
                 rec[n++] = 0;
                 f32(box.cx_px);
                 f32(box.cy_px);
                 f32(box.w_px);
                 f32(box.h_px);
                 f32(o.subject_feet_m.x);
                 f32(o.subject_feet_m.y);
                 f32(o.subject_feet_m.z);
                 for (double w : o.action.w) f32(w);
                 for (double v : o.action.v) f32(v);
                 f32(o.action.s);
                 f32(o.waypoint.position_m.x);
                 f32(o.waypoint.position_m.y);
                 f32(o.waypoint.position_m.z);
                 f32(o.waypoint.yaw_rad);
                 f32(o.waypoint.gimbal_pitch_rad);
                 for (float p : o.live_probability) f32(p);
                 ctx.emit(rt::RecordType::kState, fa::channel::kStateVision, rec, n);
               });
  g_log.drain();
  m.work_done = all_localised && film::finite(o.waypoint.position_m) && g_log.log.dropped_records() == 0 ? units : 0;
  if (m.work_done == 0) m.what = "camera_motion: the synthetic box did not localise (or the waypoint was not finite)";
  with_ns(m, kCameraMotionTask, m.what);
  return m;
}

// health: HealthTask::run: the one statistics record (48 bytes) packed from the three LET
// snapshots and emitted to a flight-log ring; the task counts 1 unit (record) per job.
Measurement measure_health(int reps) {
  Measurement m;
  m.what = "film::app::pack_health_record (HealthTask's record) emitted to a log ring; 1 unit/job";
  m.path = "scalar";
  if (!g_log.open()) {
    m.what = "health: the probe's flight-log ring did not open";
    return m;
  }
  static fa::LinkSnapshot l;
  static fa::VisionOutput v;
  static fa::ControlOutput c;
  l.phase = fa::LinkPhase::kFlying;
  l.link_up = true;
  rt::TaskContext ctx = g_log.context(kHealthTask);
  std::size_t size = 0;
  time_batches(reps, kInnerHealth, m, [] { g_log.drain(); },
               [&](int k) {
                 ctx.release_ns = static_cast<rt::TimeNs>(k + 1) * rt::kNsPerS;
                 v.frames = static_cast<std::uint64_t>(4 * k);
                 l.telemetry_pushes = static_cast<std::uint32_t>(100 * k);
                 std::uint8_t rec[fa::kHealthRecordBytes];
                 const std::size_t n = fa::pack_health_record(l, v, c, rec);
                 ctx.emit(rt::RecordType::kState, fa::channel::kStateHealth, rec, n);
                 size = n;
               });
  g_log.drain();
  m.work_done = size == 48 && g_log.log.dropped_records() == 0 ? 1 : 0;
  with_ns(m, kHealthTask, m.what);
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
    case kCanLinkTask: return measure_can_link(reps);
    case kStateEstimateTask: return measure_state_estimate(reps);
    case kTrackingControlTask: return measure_tracking_control(reps);
    case kSafetySupervisorTask: return measure_safety_supervisor(reps);
    case kCameraMotionTask: return measure_camera_motion(reps);
    case kHealthTask: return measure_health(reps);
    default: break;
  }
  Measurement m;
  m.what = "not measured: the task's code is not there yet";
  return m;
}

}  // namespace imitfilm::boards::probe
