#include "sim/dataset/dataset_writer.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "sim/dataset/atomic_file.hpp"

namespace imitfilm::sim {

namespace fs = std::filesystem;

std::string clip_relative_path(const PlannedClip& c) {
  char b[96];
  std::snprintf(b, sizeof b, "clips/%04d_%s_%s.avi", c.id, to_string(c.split), to_string(c.style));
  return b;
}

namespace {

std::string index_json(const DatasetSummary& s, const DatasetOptions& o, const std::vector<ClipWriteStats>& st) {
  std::string j = "{\n";
  char b[512];
  std::snprintf(b, sizeof b,
                "\"format\":\"imitfilm-dataset-1\",\n\"seed\":%" PRIu64 ",\n\"scale\":%d,\n\"later_shots\":%g,\n\"fps\":%g,\n"
                "\"clip_count\":%zu,\n\"total_seconds\":%.2f,\n\"frames\":%lld,\n",
                o.seed, o.scale, o.later_shot_share, kDatasetFps, s.plan.size(), s.total_seconds, s.frames);
  j += b;
  j += "\"styles\":{\n";
  for (int k = 0; k < kStyleCount; ++k) {
    std::snprintf(b, sizeof b, " \"%s\":{\"index\":%d,\"clips\":%d,\"seconds\":%.2f,\"train\":%d,\"test\":%d}%s\n",
                  to_string(kAllStyles[k]), k, s.clips_per_style[k], s.seconds_per_style[k], s.train_per_style[k],
                  s.test_per_style[k], k + 1 < kStyleCount ? "," : "");
    j += b;
  }
  int train = 0, test = 0;
  for (const auto& c : s.plan) (c.split == Split::kTrain ? train : test)++;
  std::snprintf(b, sizeof b, "},\n\"splits\":{\"train\":%d,\"test\":%d},\n\"clips\":[\n", train, test);
  j += b;
  for (std::size_t i = 0; i < s.plan.size(); ++i) {
    const PlannedClip& c = s.plan[i];
    const std::string video = clip_relative_path(c);
    const ClipFiles f = clip_files_for(video, o.clip.luma);
    std::snprintf(b, sizeof b,
                  " {\"id\":%d,\"style\":\"%s\",\"style_index\":%d,\"split\":\"%s\",\"seconds\":%.2f,"
                  "\"frames\":%d,\"seed\":%" PRIu64 ",\"video\":\"%s\",\"luma\":\"%s\",\"labels\":\"%s\","
                  "\"digest\":\"%016" PRIx64 "\"",
                  c.id, to_string(c.style), static_cast<int>(c.style), to_string(c.split), c.duration_s(), c.frames,
                  c.seed, o.clip.write_video ? f.video.c_str() : "", f.luma.c_str(),
                  f.labels.c_str(), st[i].digest);
    j += b;
    if (c.lead_in) {
      std::snprintf(b, sizeof b, ",\"lead_in\":\"%s\",\"lead_in_s\":%.2f", to_string(*c.lead_in), c.lead_in_s());
      j += b;
    }
    j += i + 1 < s.plan.size() ? "},\n" : "}\n";
  }
  j += "]\n}\n";
  return j;
}

}  // namespace

DatasetSummary write_dataset(const std::string& dir, const DatasetOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  DatasetSummary s;
  s.plan = plan_dataset(o.seed, o.scale, o.later_shot_share);
  ensure_writable_dir(dir);
  const std::string clips_dir = (fs::path(dir) / "clips").string();
  ensure_writable_dir(clips_dir);
  s.index_path = (fs::path(dir) / "index.json").string();
  // An old index would make a half-rewritten folder look complete.
  std::remove(s.index_path.c_str());

  std::vector<ClipWriteStats> stats(s.plan.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mu;
  std::string error;
  int done = 0;
  auto worker = [&]() {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= s.plan.size() || failed.load()) return;
      const PlannedClip& c = s.plan[i];
      try {
        ClipSpec spec;
        spec.style = c.style;
        spec.seed = c.seed;
        spec.duration_s = c.duration_s();
        spec.fps = kDatasetFps;
        spec.lead_in = c.lead_in;
        spec.lead_in_s = c.lead_in_s();
        Clip clip(spec);
        stats[i] = write_clip(clip, (fs::path(dir) / clip_relative_path(c)).string(), o.clip);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mu);
        if (!failed.exchange(true)) error = "clip " + std::to_string(c.id) + ": " + e.what();
        return;
      }
      std::lock_guard<std::mutex> lock(mu);
      ++done;
      if (o.progress) o.progress(done, static_cast<int>(s.plan.size()));
    }
  };
  const int n_threads = std::clamp(o.threads, 1, 2);
  std::vector<std::thread> pool;
  for (int k = 0; k < n_threads; ++k) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (failed) throw std::runtime_error(error);

  for (std::size_t i = 0; i < s.plan.size(); ++i) {
    const PlannedClip& c = s.plan[i];
    const int k = static_cast<int>(c.style);
    s.clips_per_style[k]++;
    (c.split == Split::kTrain ? s.train_per_style : s.test_per_style)[k]++;
    s.seconds_per_style[k] += c.duration_s();
    s.total_seconds += c.duration_s();
    s.frames += stats[i].frames;
    s.render_s += stats[i].render_s;
  }
  write_file_atomically(s.index_path, index_json(s, o, stats));
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace imitfilm::sim
