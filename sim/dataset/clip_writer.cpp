#include "sim/dataset/clip_writer.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

#include "sim/dataset/atomic_file.hpp"
#include "sim/groundtruth/labels_io.hpp"

namespace imitfilm::sim {

namespace fs = std::filesystem;

std::optional<LumaFormat> parse_luma_format(const std::string& name) {
  if (name == "y8") return LumaFormat::kY8;
  if (name == "ffv1") return LumaFormat::kFfv1;
  if (name == "none") return LumaFormat::kNone;
  return std::nullopt;
}

ClipFiles clip_files_for(const std::string& video_path, LumaFormat luma) {
  fs::path p(video_path);
  ClipFiles f;
  f.video = p.string();
  f.luma = luma == LumaFormat::kNone ? "" : fs::path(p).replace_extension(luma == LumaFormat::kFfv1 ? ".mkv" : ".y8").string();
  f.labels = fs::path(p).replace_extension(".json").string();
  return f;
}

namespace {

struct TempGuard {
  std::vector<std::string> paths;
  bool armed = true;
  ~TempGuard() {
    if (!armed) return;
    for (const auto& p : paths) std::remove(p.c_str());
  }
};

}  // namespace

ClipWriteStats write_clip(Clip& clip, const std::string& video_path, const ClipWriteOptions& options) {
  using clock = std::chrono::steady_clock;
  const auto t_start = clock::now();
  const ClipFiles files = clip_files_for(video_path, options.luma);
  if (files.luma == files.video) throw std::runtime_error("the video file may not be named like the luma file");
  const std::string video_tmp = temp_path_for(files.video);
  const std::string luma_tmp = files.luma.empty() ? "" : temp_path_for(files.luma);
  TempGuard guard;
  guard.paths = {video_tmp, luma_tmp};
  // A stale labels file would make a half-rewritten clip look complete: remove it first.
  std::remove(files.labels.c_str());

  const PinholeCamera& cam = clip.camera();
  cv::VideoWriter video;
  if (options.write_video) {
    video.open(video_tmp, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), clip.spec().fps,
               cv::Size(cam.width_px, cam.height_px), true);
    if (!video.isOpened()) throw std::runtime_error("cannot open a video writer for " + video_tmp);
  }
  std::FILE* luma = nullptr;
  cv::VideoWriter luma_video;
  if (options.luma == LumaFormat::kY8) {
    luma = std::fopen(luma_tmp.c_str(), "wb");
    if (luma == nullptr) throw std::runtime_error("cannot create " + luma_tmp);
  } else if (options.luma == LumaFormat::kFfv1) {
    luma_video.open(luma_tmp, cv::VideoWriter::fourcc('F', 'F', 'V', '1'), clip.spec().fps,
                    cv::Size(cam.width_px, cam.height_px), false);
    if (!luma_video.isOpened()) throw std::runtime_error("cannot open an FFV1 writer for " + luma_tmp);
  }

  ClipLabels labels;
  labels.style_name = clip.style_name();
  labels.seed = clip.spec().seed;
  labels.fps = clip.spec().fps;
  labels.duration_s = clip.spec().duration_s;
  labels.width_px = cam.width_px;
  labels.height_px = cam.height_px;
  labels.camera = cam;
  labels.video_file = options.write_video ? fs::path(files.video).filename().string() : "";
  labels.luma_file = files.luma.empty() ? "" : fs::path(files.luma).filename().string();

  ClipWriteStats st;
  cv::Mat frame, bgr;
  std::uint64_t digest = 0xcbf29ce484222325ull;
  bool io_ok = true;
  for (int i = 0; i < clip.frame_count(); ++i) {
    const auto t0 = clock::now();
    clip.render(i, frame);
    st.render_s += std::chrono::duration<double>(clock::now() - t0).count();
    digest = frame_digest(frame, digest);
    if (luma != nullptr) {
      io_ok = io_ok && std::fwrite(frame.data, 1, frame.total(), luma) == frame.total();
    }
    if (luma_video.isOpened()) luma_video.write(frame);
    if (options.write_video) {
      cv::cvtColor(frame, bgr, cv::COLOR_GRAY2BGR);
      video.write(bgr);
    }
    labels.frames.push_back(clip.truth(i));
  }
  if (luma != nullptr) io_ok = (std::fclose(luma) == 0) && io_ok;
  if (options.write_video) video.release();
  if (luma_video.isOpened()) luma_video.release();
  if (!io_ok) throw std::runtime_error("cannot write " + luma_tmp + " (disk full?)");
  if (options.write_video && (!fs::exists(video_tmp) || fs::file_size(video_tmp) == 0)) {
    throw std::runtime_error("the video writer produced no file " + video_tmp);
  }

  const auto& segs = clip.trajectory().segments();
  for (const Segment& s : segs) {
    SegmentLabel sl{s.style, s.start_s, s.end_s, 0, -1};
    for (const FrameTruth& f : labels.frames) {
      if (f.segment == static_cast<int>(&s - segs.data())) {
        if (sl.last_frame < 0) sl.first_frame = f.index;
        sl.last_frame = f.index;
      }
    }
    // A later shot's lead-in is flown before frame 0: the clip shows only its own shot.
    if (sl.last_frame >= 0) labels.segments.push_back(sl);
  }
  labels.digest = digest;

  if (options.write_video) commit_temp(video_tmp, files.video);
  if (!files.luma.empty()) commit_temp(luma_tmp, files.luma);
  guard.armed = false;
  write_file_atomically(files.labels, labels_to_json(labels));

  st.frames = clip.frame_count();
  st.digest = digest;
  st.total_s = std::chrono::duration<double>(clock::now() - t_start).count();
  return st;
}

std::uint64_t clip_digest(Clip& clip, int max_frames) {
  cv::Mat frame;
  std::uint64_t digest = 0xcbf29ce484222325ull;
  const int n = max_frames < 0 ? clip.frame_count() : std::min(max_frames, clip.frame_count());
  for (int i = 0; i < n; ++i) {
    clip.render(i, frame);
    digest = frame_digest(frame, digest);
  }
  return digest;
}

}  // namespace imitfilm::sim
