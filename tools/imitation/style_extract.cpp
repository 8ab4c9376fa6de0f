#include "tools/imitation/style_extract.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "film/perception/front_end.hpp"
#include "film/style/segmenter.hpp"
#include "models/features/extract.hpp"
#include "models/nets/int_networks.hpp"
#include "models/nets/quant_blob.hpp"
#include "models/weights/shipped.hpp"
#include "tools/imitation/demo_camera_motion.hpp"
#include "tools/imitation/demo_segmentation.hpp"
#include "tools/imitation/demo_subject_orientation.hpp"
#include "tools/imitation/framing_cut.hpp"
#include "tools/imitation/model_set.hpp"

namespace imitfilm::imitation {

namespace {
constexpr std::size_t kSnippet = 8;
constexpr std::size_t kStride = 4;
// A later segment's first frames are the demo's hand-over from the shot before (the simulator blends
// two shots over 2 s or more around the boundary), so how the camera moves and where it stands there
// are the hand-over's, not the new shot's. A later segment's initial action and start viewpoint are
// therefore read from the snippet this many frames (4 s) after its first (clamped to the segment).
// Measured on 20 mixed demos in closed loop (session 11, tools/imitation/README.md): segments
// captured right 30 -> 32 of 54 for the action alone, 34 with the viewpoint too.
constexpr std::size_t kLaterSegmentShotDelayFrames = 16;

void softmax(const float* logits, float* p) {
  float m = logits[0];
  for (int k = 1; k < 5; ++k) m = std::max(m, logits[k]);
  float sum = 0;
  for (int k = 0; k < 5; ++k) sum += (p[k] = std::exp(logits[k] - m));
  for (int k = 0; k < 5; ++k) p[k] /= sum;
}

// The models in use (model_set.hpp), configured again whenever the choice changes.
models::nets::IntNetworks& networks(std::uint64_t& digest) {
  static models::nets::QuantModels q;
  static models::nets::IntNetworks nets;
  static bool loaded = false;
  static std::uint32_t generation = 0;
  static std::uint64_t style_digest = 0;
  const ModelSet& set = models_in_use();
  if (!loaded || generation != set.generation) {
    loaded = false;
    models::blob::BlobHeader header;
    const models::blob::BlobStatus st = set.quant.empty() ? models::weights::load_shipped(q, &header)
                                                          : models::nets::read_quant_blob(set.quant.data(), set.quant.size(), q, &header);
    if (st != models::blob::BlobStatus::kOk || nets.configure(q) != models::nets::IntStatus::kOk) {
      throw std::runtime_error(set.quant.empty() ? "the shipped models do not load (rebuild: models/weights)"
                                                 : "the models in " + set.dir + " do not load");
    }
    style_digest = models::nets::style_models_digest(q, header.data_digest);  // what the style file names
    generation = set.generation;
    loaded = true;
  }
  digest = style_digest;
  return nets;
}
ChangePointParams g_segmentation;
}  // namespace

void use_segmentation(const ChangePointParams& params) { g_segmentation = params; }
const ChangePointParams& segmentation_in_use() { return g_segmentation; }

bool choose_segmentation(double cut_penalty, double least_p, std::string& error) {
  char why[96];
  if (!(cut_penalty >= 0.0 && cut_penalty <= 1000.0)) {
    std::snprintf(why, sizeof why, "--cut-penalty wants a number in 0..1000, got %g", cut_penalty);
    error = why;
    return false;
  }
  if (!(least_p >= 0.0 && least_p <= 1.0)) {
    std::snprintf(why, sizeof why, "--least-p wants a number in 0..1, got %g", least_p);
    error = why;
    return false;
  }
  g_segmentation.cut_penalty = cut_penalty;
  g_segmentation.min_probability = least_p;
  return true;
}

StyleExtraction classify_features(const std::vector<float>& fg, const std::vector<float>& bg, int frames, double fps,
                                  bool segment, const std::vector<float>* action, Segmenter segmenter) {
  if (frames < static_cast<int>(kSnippet)) {
    throw std::runtime_error("the video has " + std::to_string(frames) + " frames; a style needs at least one snippet of " +
                             std::to_string(kSnippet) + " frames (2 s at 4 fps)");
  }
  StyleExtraction r;
  r.frames = frames;
  r.fps = fps;
  const std::size_t n = (static_cast<std::size_t>(frames) - kSnippet) / kStride + 1;
  if (n > models::kMaxStyleSteps) {
    throw std::runtime_error("the video has " + std::to_string(n) + " snippets; the style network takes at most " +
                             std::to_string(models::kMaxStyleSteps) + " (cut the video)");
  }
  r.snippets = n;
  std::uint64_t digest = 0;
  models::nets::IntNetworks& nets = networks(digest);
  std::vector<std::int8_t> fe(n * models::kFgEmbedding), be(n * models::kBgEmbedding);
  for (std::size_t k = 0; k < n; ++k) {
    if (nets.encode_fg(fg.data() + k * kStride * 6, fe.data() + k * models::kFgEmbedding) != models::nets::IntStatus::kOk ||
        nets.encode_bg(bg.data() + k * kStride * 128, be.data() + k * models::kBgEmbedding) != models::nets::IntStatus::kOk) {
      throw std::runtime_error("snippet " + std::to_string(k) + " could not be encoded (non-finite features?)");
    }
  }
  r.curve.resize(n);
  for (std::size_t k = 0; k < n; ++k) r.curve_t_s.push_back(static_cast<double>(k * kStride + kSnippet) / fps);
  std::vector<std::size_t> starts{0};
  std::vector<std::size_t> cut_frames{0};  // the frame each segment starts at (change points only)
  std::int8_t v[96];
  float logits[5];
  if (segment && segmenter == Segmenter::kChangePoints) {
    // Every run of snippets [i, k] through the style network (n <= kMaxStyleSteps, so at most
    // n^2 / 2 runs), then the best segmentation (demo_segmentation.hpp).
    PrefixTable table;
    table.n = n;
    table.log_p.assign(n * n, {});
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = i; k < n; ++k) {
        nets.style(fe.data() + i * models::kFgEmbedding, be.data() + i * models::kBgEmbedding, k - i + 1, v, logits);
        float p[5];
        softmax(logits, p);
        for (int c = 0; c < 5; ++c) table.log_p[i * n + k][c] = std::log(std::max(p[c], 1e-30f));
      }
    }
    // The framing evidence where each snippet starts (framing_cut.hpp), for the cut bonus.
    std::vector<std::size_t> snippet_starts(n);
    for (std::size_t i = 0; i < n; ++i) snippet_starts[i] = i * kStride;
    const std::vector<double> framing = framing_change_scores(fg, static_cast<std::size_t>(frames), snippet_starts);
    const DemoSegmentation ds = segment_by_change_points(table, segmentation_in_use(), &framing);
    starts = ds.starts;
    // Then each cut to the frame where the framing changes (framing_cut.hpp), never closer than a
    // snippet to the cut before it or to the next one; the segment's network verdict and style
    // feature are taken over the snippets from the one nearest the moved cut.
    cut_frames.assign(1, 0);
    for (std::size_t s = 1; s < starts.size(); ++s) {
      const std::size_t next = s + 1 < starts.size() ? starts[s + 1] * kStride : static_cast<std::size_t>(frames);
      std::size_t cut = starts[s] * kStride;
      const std::size_t lo = cut_frames[s - 1] + kSnippet;
      if (next >= kSnippet && lo < next - kSnippet) {
        cut = refine_cut_by_framing(fg, static_cast<std::size_t>(frames), cut, lo, next - kSnippet);
      }
      cut_frames.push_back(cut);
      starts[s] = (cut + kStride / 2) / kStride;
    }
    for (std::size_t s = 1; s < starts.size(); ++s) r.cut_t_s.push_back(static_cast<double>(cut_frames[s]) / fps);
    std::size_t seg_i = 0;
    for (std::size_t k = 0; k < n; ++k) {
      while (seg_i + 1 < starts.size() && starts[seg_i + 1] <= k) ++seg_i;
      for (int c = 0; c < 5; ++c) r.curve[k][static_cast<std::size_t>(c)] = static_cast<float>(std::exp(table.at(starts[seg_i], k)[c]));
    }
  } else {
    film::StyleSegmenter seg;
    for (std::size_t k = 0; k < n; ++k) {
      for (int attempt = 0; attempt < 2; ++attempt) {
        const std::size_t s0 = starts.back();
        nets.style(fe.data() + s0 * models::kFgEmbedding, be.data() + s0 * models::kBgEmbedding, k - s0 + 1, v, logits);
        softmax(logits, r.curve[k].data());
        if (!segment || !seg.observe(r.curve[k].data())) break;
        starts.push_back(k);  // cut before this snippet: reset and feed it again
        r.cut_t_s.push_back(static_cast<double>(k * kStride) / fps);
      }
    }
  }
  film::StyleFile& sf = r.file;
  sf.model_digest = digest;
  // Where segment i starts: the moved cut's frame where there is one, else its first snippet's.
  const auto start_frame = [&](std::size_t i) { return i < cut_frames.size() ? cut_frames[i] : starts[i] * kStride; };
  for (std::size_t i = 0; i < starts.size() && sf.n_segments < film::kMaxSegments; ++i) {
    const std::size_t s0 = starts[i];
    const std::size_t s1 = i + 1 < starts.size() ? starts[i + 1] : n;  // exclusive
    film::StyleSegment& out = sf.segments[sf.n_segments++];
    nets.style(fe.data() + s0 * models::kFgEmbedding, be.data() + s0 * models::kBgEmbedding, s1 - s0, out.v, logits);
    softmax(logits, out.probability);
    int best = 0;
    for (int c = 1; c < 5; ++c) best = out.probability[c] > out.probability[best] ? c : best;
    out.style = static_cast<std::uint8_t>(best);
    out.start_s = static_cast<float>(static_cast<double>(start_frame(i)) / fps);
    const double end_s = static_cast<double>(i + 1 < starts.size() ? start_frame(i + 1) : static_cast<std::size_t>(frames)) / fps;
    out.duration_s = static_cast<float>(end_s - out.start_s);
    // Framing: the median on-screen height of the visible subject over the segment's frames.
    const std::size_t f0 = s0 * kStride;
    const std::size_t f1 = std::min(static_cast<std::size_t>(frames), i + 1 < starts.size() ? s1 * kStride : static_cast<std::size_t>(frames));
    std::vector<float> hs;
    for (std::size_t f = f0; f < f1; ++f) {
      const float h = fg[f * 6 + 3];
      if (h > 0.0f) hs.push_back(h);
    }
    if (!hs.empty()) {
      std::nth_element(hs.begin(), hs.begin() + static_cast<long>(hs.size() / 2), hs.end());
      out.framing_s = std::min(1.0f, hs[hs.size() / 2]);
      std::sort(hs.begin(), hs.end());
      out.framing_range[0] = std::min(1.0f, hs[hs.size() / 10]);
      out.framing_range[1] = std::min(1.0f, hs[(hs.size() * 9) / 10]);
    }
    // Where the segment's own shot starts: its first snippet, or for a later segment the snippet
    // after the hand-over (kLaterSegmentShotDelayFrames).
    std::size_t shot_f0 = f0;
    if (i > 0 && f1 >= f0 + kSnippet) shot_f0 = std::min(f0 + kLaterSegmentShotDelayFrames, f1 - kSnippet);
    // How the demo starts framing the subject: its mean orientation over that snippet.
    double os = 0.0, oc = 0.0;
    int seen = 0;
    for (std::size_t f = shot_f0; f < shot_f0 + kSnippet && f < static_cast<std::size_t>(frames); ++f) {
      if (fg[f * 6 + 3] <= 0.0f) continue;
      os += fg[f * 6 + 4];
      oc += fg[f * 6 + 5];
      ++seen;
    }
    const double on = std::sqrt(os * os + oc * oc);
    if (seen > 0 && on > 1e-6) {
      out.start_orient[0] = static_cast<float>(os / on);
      out.start_orient[1] = static_cast<float>(oc / on);
    }
    // The demo camera's action at the end of that snippet (a_k of the training data).
    const std::size_t fa = shot_f0 + kSnippet - 1;
    if (action != nullptr && action->size() >= static_cast<std::size_t>(frames) * 7 && fa < static_cast<std::size_t>(frames)) {
      bool ok = true;
      for (int k = 0; k < 7; ++k) {
        const float a = (*action)[fa * 7 + static_cast<std::size_t>(k)];
        const float lim = k < 3 ? 10.0f : (k < 6 ? 1.5f : 1.0f);
        ok = ok && a >= -lim && a <= lim;
        out.initial_action[k] = a;
      }
      out.has_initial_action = ok;
      if (!ok) std::fill(out.initial_action, out.initial_action + 7, 0.0f);
    }
  }
  return r;
}

StyleExtraction extract_style_from_labels(const std::string& labels_path, Segmenter segmenter, DemoMotion motion) {
  models::features::ClipFeatures c = models::features::extract_clip(labels_path);
  if (motion == DemoMotion::kEstimated) {
    const DemoCameraMotion m = estimate_demo_camera_motion(c.fg, c.bg, c.frames);
    apply_estimated_orientation(c.fg, m, c.frames, 4.0);  // demo_subject_orientation.hpp
    return classify_features(c.fg, c.bg, c.frames, 4.0, true, &m.action, segmenter);
  }
  return classify_features(c.fg, c.bg, c.frames, 4.0, true, &c.action, segmenter);
}

const char* to_string(DemoMotion a) { return a == DemoMotion::kEstimated ? "estimated" : "labels"; }

bool parse_demo_motion(const char* text, DemoMotion& out) {
  if (text == nullptr) return false;
  const std::string t = text;
  if (t == "labels" || t == "estimated") {
    out = t == "labels" ? DemoMotion::kLabels : DemoMotion::kEstimated;
    return true;
  }
  return false;
}

bool demo_box_fits(const double box[4]) {
  return box[2] >= kMinDemoBoxPx && box[3] >= kMinDemoBoxPx && box[0] >= 0 && box[1] >= 0 && box[0] + box[2] <= 640 &&
         box[1] + box[3] <= 480;
}

StyleExtraction extract_style_from_video(const std::string& path, const double box[4], Segmenter segmenter) {
  return extract_style_from_video(read_demo_video(path), box, segmenter);
}

StyleExtraction extract_style_from_video(const DemoVideo& video, const double source_box[4], Segmenter segmenter) {
  return extract_style_from_video(video, source_box, nullptr, segmenter);
}

StyleExtraction extract_style_from_video(const DemoVideo& video, const double* source_box, const DemoDetections* detections,
                                         Segmenter segmenter) {
  if (detections != nullptr && detections->found.size() != video.frames.size()) {
    throw std::runtime_error("the detections were read for another video");
  }
  double box[4];
  if (source_box != nullptr) {
    demo_box_in_model_picture(video, source_box, box);  // throws with the reason
  } else if (detections != nullptr && !detections->found.empty() && detections->found[0] != 0) {
    std::copy(detections->box[0].begin(), detections->box[0].end(), box);
  } else {
    throw std::runtime_error("no first box: give --box x,y,w,h, or a detection at the video's first frame (time 0)");
  }
  static film::FrontEnd front;  // ~9 MiB: static storage
  film::FrontEndConfig config{};
  config.subject.min_box_px = static_cast<float>(kMinDemoBoxPx);
  config.subject.box_sized_windows = true;  // a small, flat subject's own points (subject_tracker.hpp)
  front.configure(config);
  const double fps = kModelFps;
  std::vector<float> fg, bg;
  int frames = 0;
  for (const cv::Mat& grey : video.frames) {
    const klt::ImageView view{grey.data, grey.cols, grey.rows, static_cast<int32_t>(grey.step[0])};
    film::FrameFeatures ff;
    if (frames == 0) {
      const film::PixelBox b{static_cast<float>(box[0] + box[2] / 2), static_cast<float>(box[1] + box[3] / 2),
                             static_cast<float>(box[2]), static_cast<float>(box[3])};
      if (front.start(view, b) != film::FrontEndStatus::kOk) {
        char why[96];
        std::snprintf(why, sizeof why, "the box does not lie inside the 640x480 image (or is under %g px)", kMinDemoBoxPx);
        throw std::runtime_error(why);
      }
      ff.fg = film::make_fg_feature(b.cx, b.cy, b.w, b.h, 640, 480, 0.0, 1.0);  // frame 0 has no motion
    } else {
      // A detector's box where there is one (the port replaces the track), else the tracker's.
      const std::size_t f = static_cast<std::size_t>(frames);
      film::PixelBox det{};
      const bool detected = detections != nullptr && detections->found[f] != 0;
      if (detected) {
        const std::array<double, 4>& d = detections->box[f];
        det = film::PixelBox{static_cast<float>(d[0] + d[2] / 2), static_cast<float>(d[1] + d[3] / 2), static_cast<float>(d[2]),
                             static_cast<float>(d[3])};
      }
      if (front.step(view, static_cast<float>(1.0 / fps), detected ? &det : nullptr, 0.0, 1.0, ff) != film::FrontEndStatus::kOk) {
        throw std::runtime_error("frame " + std::to_string(frames) + " could not be processed");
      }
    }
    fg.insert(fg.end(), ff.fg.begin(), ff.fg.end());
    bg.insert(bg.end(), ff.bg.begin(), ff.bg.end());
    ++frames;
  }
  // A video carries no camera motion and no orientation: each segment's initial action is estimated
  // from its motion field (demo_camera_motion.hpp), the orientation from the subject's travel with
  // that motion (demo_subject_orientation.hpp).
  const DemoCameraMotion m = estimate_demo_camera_motion(fg, bg, frames);
  apply_estimated_orientation(fg, m, frames, fps);
  StyleExtraction r = classify_features(fg, bg, frames, fps, true, &m.action, segmenter);
  r.source_fps = video.source_fps;
  r.source_width = video.source_width;
  r.source_height = video.source_height;
  r.source_frames = video.source_frames;
  r.detections_used = detections != nullptr ? detections->used : -1;
  return r;
}

StyleExtraction extract_style_from_video_and_detections(const DemoVideo& video, const double* box, const char* detections_path,
                                                        Segmenter segmenter) {
  if (detections_path == nullptr) return extract_style_from_video(video, box, nullptr, segmenter);
  const DemoDetections det = read_demo_detections(detections_path, video);
  return extract_style_from_video(video, box, &det, segmenter);
}

void write_style_file(const film::StyleFile& f, const std::string& path) {
  std::uint8_t buf[film::kMaxStyleFileBytes];
  std::size_t n = 0;
  const film::StyleFileStatus st = film::encode_style_file(f, buf, sizeof buf, n);
  if (st != film::StyleFileStatus::kOk) throw std::runtime_error(std::string("style file: ") + film::to_string(st));
  const std::string tmp = path + ".partial";
  std::FILE* fp = std::fopen(tmp.c_str(), "wb");
  bool ok = fp != nullptr && std::fwrite(buf, 1, n, fp) == n;
  if (fp != nullptr) ok = std::fclose(fp) == 0 && ok;
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
    throw std::runtime_error("cannot write the style file '" + path + "': " + std::strerror(errno));
  }
}

film::StyleFile read_style_file(const std::string& path, std::vector<std::uint8_t>* raw) {
  std::FILE* fp = std::fopen(path.c_str(), "rb");
  if (fp == nullptr) throw std::runtime_error("cannot read the style file '" + path + "': " + std::strerror(errno));
  std::vector<std::uint8_t> data(film::kMaxStyleFileBytes + 1);
  const std::size_t n = std::fread(data.data(), 1, data.size(), fp);
  std::fclose(fp);
  data.resize(n);
  film::StyleFile f;
  const film::StyleFileStatus st = film::decode_style_file(data.data(), data.size(), f);
  if (st != film::StyleFileStatus::kOk) {
    throw std::runtime_error("'" + path + "' is not a usable style file: " + film::to_string(st) +
                             " (make it again with `imitfilm style --out`)");
  }
  if (raw != nullptr) *raw = data;
  return f;
}

}  // namespace imitfilm::imitation
