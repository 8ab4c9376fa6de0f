#include "models/features/extract.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "kernels/klt/pyramid.hpp"
#include "kernels/klt/tracks.hpp"
#include "sim/groundtruth/labels_io.hpp"

namespace fs = std::filesystem;

namespace imitfilm::models::features {

std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

namespace {

constexpr std::uint32_t kCacheMagic = 0x31544146;  // "FAT1"
constexpr std::uint32_t kCacheVersion = 1;

// Reads the luma frames of a clip: raw .y8 (frames x w x h bytes) or a lossless FFV1 .mkv.
class LumaSource {
 public:
  LumaSource(const std::string& path, int w, int h, int frames) : w_(w), h_(h), frames_(frames) {
    if (path.size() > 3 && path.substr(path.size() - 3) == ".y8") {
      in_.open(path, std::ios::binary);
      if (!in_) throw std::runtime_error(path + ": cannot open the luma file");
      in_.seekg(0, std::ios::end);
      const auto bytes = static_cast<long long>(in_.tellg());
      if (bytes != static_cast<long long>(w) * h * frames) {
        throw std::runtime_error(path + ": luma file has " + std::to_string(bytes) + " bytes, the labels need " +
                                 std::to_string(static_cast<long long>(w) * h * frames));
      }
      in_.seekg(0);
      raw_ = true;
    } else {
      cap_.open(path);
      if (!cap_.isOpened()) throw std::runtime_error(path + ": cannot open the luma video");
    }
    path_ = path;
  }
  // Next frame into a continuous CV_8UC1 w x h image.
  void next(cv::Mat& grey) {
    grey.create(h_, w_, CV_8UC1);
    if (raw_) {
      in_.read(reinterpret_cast<char*>(grey.data), static_cast<std::streamsize>(w_) * h_);
      if (!in_) throw std::runtime_error(path_ + ": short read");
      return;
    }
    cv::Mat f;
    if (!cap_.read(f) || f.empty()) throw std::runtime_error(path_ + ": fewer frames than the labels say");
    if (f.channels() == 3) {
      cv::cvtColor(f, grey, cv::COLOR_BGR2GRAY);
    } else {
      f.copyTo(grey);
    }
    if (grey.cols != w_ || grey.rows != h_) throw std::runtime_error(path_ + ": frame size differs from the labels");
  }

 private:
  std::ifstream in_;
  cv::VideoCapture cap_;
  std::string path_;
  int w_, h_, frames_;
  bool raw_ = false;
};

int split_from_name(const std::string& stem, bool& train) {
  if (stem.find("_train_") != std::string::npos) {
    train = true;
    return 0;
  }
  if (stem.find("_test_") != std::string::npos) {
    train = false;
    return 0;
  }
  return -1;
}

// The big KLT objects of one worker (about 8 MiB): on the heap, never on the stack.
struct KltWork {
  klt::Pyramid pyr[2];
  klt::TrackManager tracks;
};

void write_cache(const std::string& path, const ClipFeatures& c, std::uint64_t key) {
  const std::string tmp = path + ".part";
  {
    std::ofstream o(tmp, std::ios::binary);
    if (!o) return;  // the cache is an optimisation: an unwritable folder only costs time
    const std::uint32_t hdr[4] = {kCacheMagic, kCacheVersion, static_cast<std::uint32_t>(c.frames),
                                  static_cast<std::uint32_t>(c.style)};
    o.write(reinterpret_cast<const char*>(hdr), sizeof hdr);
    o.write(reinterpret_cast<const char*>(&key), sizeof key);
    o.write(reinterpret_cast<const char*>(c.fg.data()), static_cast<std::streamsize>(c.fg.size() * 4));
    o.write(reinterpret_cast<const char*>(c.bg.data()), static_cast<std::streamsize>(c.bg.size() * 4));
    o.write(reinterpret_cast<const char*>(c.action.data()), static_cast<std::streamsize>(c.action.size() * 4));
    if (!o) return;
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
}

bool read_cache(const std::string& path, std::uint64_t key, ClipFeatures& c) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::uint32_t hdr[4];
  std::uint64_t k = 0;
  in.read(reinterpret_cast<char*>(hdr), sizeof hdr);
  in.read(reinterpret_cast<char*>(&k), sizeof k);
  if (!in || hdr[0] != kCacheMagic || hdr[1] != kCacheVersion || k != key || hdr[2] > 100000 || hdr[3] >= 5) return false;
  c.frames = static_cast<int>(hdr[2]);
  c.style = static_cast<int>(hdr[3]);
  c.fg.resize(static_cast<std::size_t>(c.frames) * kFgDim);
  c.bg.resize(static_cast<std::size_t>(c.frames) * kBgDim);
  c.action.resize(static_cast<std::size_t>(c.frames) * kActDim);
  in.read(reinterpret_cast<char*>(c.fg.data()), static_cast<std::streamsize>(c.fg.size() * 4));
  in.read(reinterpret_cast<char*>(c.bg.data()), static_cast<std::streamsize>(c.bg.size() * 4));
  in.read(reinterpret_cast<char*>(c.action.data()), static_cast<std::streamsize>(c.action.size() * 4));
  return static_cast<bool>(in);
}

// The features of a sequence of frames with their ground truth (the shared core of extract_clip and
// extract_frames): FG from the true box and orientation, BG from the KLT motion field on the pixels.
void fill_features(const std::vector<sim::FrameTruth>& frames, double fps, const std::function<void(int, cv::Mat&)>& frame_at,
                   KltWork& work, ClipFeatures& c, const std::string& where) {
  const int w = klt::kMaxWidth, h = klt::kMaxHeight;
  c.frames = static_cast<int>(frames.size());
  c.fg.assign(static_cast<std::size_t>(c.frames) * kFgDim, 0.0f);
  c.bg.assign(static_cast<std::size_t>(c.frames) * kBgDim, 0.0f);
  c.action.assign(static_cast<std::size_t>(c.frames) * kActDim, 0.0f);
  const float dt_s = static_cast<float>(1.0 / fps);
  klt::KltParams kp;  // the tracker's defaults: window 21, 3 levels, 30 iterations
  cv::Mat grey;
  for (int i = 0; i < c.frames; ++i) {
    const sim::FrameTruth& t = frames[static_cast<std::size_t>(i)];
    fg_from_box(t.box_x, t.box_y, t.box_w, t.box_h, t.orient_sin, t.orient_cos, w, h, t.visible,
                c.fg.data() + static_cast<std::size_t>(i) * kFgDim);
    float* a = c.action.data() + static_cast<std::size_t>(i) * kActDim;
    for (int k = 0; k < 3; ++k) {
      a[k] = static_cast<float>(t.action_w_rad_s[k]);
      a[3 + k] = static_cast<float>(t.action_v_dir[k]);
    }
    a[6] = static_cast<float>(t.action_s);

    frame_at(i, grey);
    if (grey.cols != w || grey.rows != h || grey.type() != CV_8UC1) throw std::runtime_error(where + ": frame " + std::to_string(i) + " is not 640x480 luma");
    klt::Pyramid& cur = work.pyr[i & 1];
    const klt::ImageView view{grey.data, w, h, static_cast<std::int32_t>(grey.step[0])};
    klt::Status st = cur.build(view, kp.levels, kp.win);
    if (st != klt::Status::kOk) throw std::runtime_error(where + ": pyramid: " + klt::to_string(st));
    klt::SubjectBox box{static_cast<float>(t.box_x), static_cast<float>(t.box_y), static_cast<float>(t.box_w),
                        static_cast<float>(t.box_h), t.visible};
    if (i == 0) {
      st = work.tracks.reset(cur, box);  // frame 0 has no motion: its field stays zero
    } else {
      klt::MotionField field;
      st = work.tracks.step(work.pyr[(i - 1) & 1], cur, box, kp, dt_s, field);
      for (std::size_t k = 0; k < kBgDim; ++k) c.bg[static_cast<std::size_t>(i) * kBgDim + k] = field.values[k];
    }
    if (st != klt::Status::kOk) throw std::runtime_error(where + ": tracking: " + klt::to_string(st));
  }
}

ClipFeatures extract_with(const sim::ClipLabels& labels, const std::string& labels_path, KltWork& work) {
  ClipFeatures c;
  const fs::path lp(labels_path);
  c.name = lp.stem().string();
  if (split_from_name(c.name, c.train) < 0) c.train = true;
  if (labels.segments.empty()) throw std::runtime_error(labels_path + ": no style segments");
  c.style = static_cast<int>(labels.segments.front().style);
  c.frames = static_cast<int>(labels.frames.size());
  const int w = labels.width_px, h = labels.height_px;
  if (w != klt::kMaxWidth || h != klt::kMaxHeight) {
    throw std::runtime_error(labels_path + ": frames must be 640x480, got " + std::to_string(w) + "x" + std::to_string(h));
  }
  if (labels.luma_file.empty()) throw std::runtime_error(labels_path + ": the clip has no exact luma file (write the dataset with --luma y8)");
  if (labels.fps <= 0) throw std::runtime_error(labels_path + ": fps must be positive");
  LumaSource src((lp.parent_path() / labels.luma_file).string(), w, h, c.frames);
  fill_features(labels.frames, labels.fps, [&](int, cv::Mat& grey) { src.next(grey); }, work, c, labels_path);
  return c;
}

}  // namespace

ClipFeatures extract_frames(const std::vector<sim::FrameTruth>& frames, double fps,
                            const std::function<void(int, cv::Mat&)>& frame_at, const std::string& name) {
  if (!(fps > 0)) throw std::runtime_error(name + ": fps must be positive");
  ClipFeatures c;
  c.name = name;
  c.train = false;
  c.style = frames.empty() ? 0 : static_cast<int>(frames.front().style);
  auto work = std::make_unique<KltWork>();
  fill_features(frames, fps, frame_at, *work, c, name);
  return c;
}

ClipFeatures extract_clip(const std::string& labels_path) {
  const sim::ClipLabels labels = sim::read_labels(labels_path);
  auto work = std::make_unique<KltWork>();
  return extract_with(labels, labels_path, *work);
}

DatasetFeatures load_dataset(const std::string& dir, const LoadOptions& options) {
  const fs::path clips_dir = fs::path(dir) / "clips";
  std::vector<std::string> paths;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(clips_dir, ec)) {
    const std::string n = e.path().filename().string();
    if (e.path().extension() == ".json" && !n.empty() && n[0] != '.') paths.push_back(e.path().string());
  }
  if (ec || paths.empty()) {
    throw std::runtime_error(dir + ": no clips found under clips/ (make a dataset with `imitfilm dataset --out " + dir + "`)");
  }
  std::sort(paths.begin(), paths.end());
  const fs::path cache_dir = fs::path(dir) / ".features-v1";
  if (options.use_cache) fs::create_directories(cache_dir, ec);

  std::vector<ClipFeatures> out(paths.size());
  std::vector<char> keep(paths.size(), 0);
  std::atomic<std::size_t> next{0};
  std::atomic<int> cached{0};
  std::mutex mu;
  int done = 0;
  std::string error;
  const auto t0 = std::chrono::steady_clock::now();
  auto worker = [&]() {
    std::unique_ptr<KltWork> work;
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= paths.size()) return;
      try {
        const sim::ClipLabels labels = sim::read_labels(paths[i]);
        const bool mixed = labels.style_name == "mixed" || labels.segments.size() != 1;
        if (!mixed || options.include_mixed) {
          const std::string stem = fs::path(paths[i]).stem().string();
          const std::string cpath = (cache_dir / (stem + ".bin")).string();
          ClipFeatures c;
          if (options.use_cache && read_cache(cpath, labels.digest, c) &&
              c.frames == static_cast<int>(labels.frames.size())) {
            c.name = stem;
            if (split_from_name(stem, c.train) < 0) c.train = true;
            cached.fetch_add(1);
          } else {
            if (!work) work = std::make_unique<KltWork>();
            c = extract_with(labels, paths[i], *work);
            if (options.use_cache) write_cache(cpath, c, labels.digest);
          }
          out[i] = std::move(c);
          keep[i] = 1;
        }
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mu);
        if (error.empty()) error = e.what();
      }
      std::lock_guard<std::mutex> lock(mu);
      ++done;
      if (options.progress) options.progress(done, static_cast<int>(paths.size()));
    }
  };
  const int nthreads = std::max(1, std::min(options.threads, 8));
  std::vector<std::thread> pool;
  for (int k = 0; k < nthreads; ++k) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  if (!error.empty()) throw std::runtime_error(error);

  DatasetFeatures d;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!keep[i]) continue;
    ClipFeatures& c = out[i];
    std::uint64_t h = d.digest == 0 ? 1469598103934665603ull : d.digest;
    h = fnv1a(c.name.data(), c.name.size(), h);
    const int meta[3] = {c.style, c.train ? 1 : 0, c.frames};
    h = fnv1a(meta, sizeof meta, h);
    h = fnv1a(c.fg.data(), c.fg.size() * 4, h);
    h = fnv1a(c.bg.data(), c.bg.size() * 4, h);
    h = fnv1a(c.action.data(), c.action.size() * 4, h);
    d.digest = h;
    d.clips.push_back(std::move(c));
  }
  d.cached = cached.load();
  d.extract_s = d.cached == static_cast<int>(d.clips.size())
                    ? 0.0
                    : std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return d;
}

}  // namespace imitfilm::models::features
