#include "tools/imitation/imitation_job.hpp"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <opencv2/core.hpp>

#include "rt/log_reader.hpp"
#include "sim/groundtruth/labels_io.hpp"
#include "tools/imitation/model_set.hpp"

namespace imitfilm::imitation {

namespace {
double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
bool ends_with(const std::string& s, const char* suffix) {
  const std::size_t n = std::strlen(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}
}  // namespace

DemoInput load_demo(const std::string& path, const double* box, DemoMotion motion, const char* detections) {
  DemoInput d;
  d.description = path.substr(path.rfind('/') + 1);
  if (ends_with(path, ".json")) {
    const sim::ClipLabels labels = sim::read_labels(path);
    if (labels.luma_file.empty()) throw std::runtime_error(path + ": the demo has no exact frames (render it with --luma y8)");
    const std::string dir = path.find('/') == std::string::npos ? "." : path.substr(0, path.rfind('/'));
    std::ifstream in(dir + "/" + labels.luma_file, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read the demo's frames '" + dir + "/" + labels.luma_file + "'");
    for (std::size_t i = 0; i < labels.frames.size(); ++i) {
      cv::Mat f(480, 640, CV_8UC1);
      in.read(reinterpret_cast<char*>(f.data), 640 * 480);
      if (!in) throw std::runtime_error("the demo's frame file is shorter than its labels say");
      d.frames.push_back(f);
    }
    d.style = extract_style_from_labels(path, Segmenter::kChangePoints, motion);
    return d;
  }
  if (box == nullptr && detections == nullptr) {
    throw std::runtime_error("a demo video needs the subject's first box: --box x,y,w,h (or --detections FILE with one at time 0)");
  }
  DemoVideo video = read_demo_video(path);  // its frames at 4 fps, 640x480 (demo_video.hpp)
  d.style = extract_style_from_video_and_detections(video, box, detections);
  d.frames = std::move(video.frames);
  return d;
}

DemoInput demo_from_style_file(const std::string& path, std::vector<std::uint8_t>& raw) {
  DemoInput d;
  d.description = path.substr(path.rfind('/') + 1);
  d.style.file = read_style_file(path, &raw);
  return d;
}

std::vector<std::uint8_t> style_file_bytes(const film::StyleFile& f) {
  std::vector<std::uint8_t> b(film::kMaxStyleFileBytes);
  std::size_t n = 0;
  const film::StyleFileStatus st = film::encode_style_file(f, b.data(), b.size(), n);
  if (st != film::StyleFileStatus::kOk) throw std::runtime_error(std::string("style file: ") + film::to_string(st));
  b.resize(n);
  return b;
}

bool replay_log(const std::string& path, rt::ReplayReport& report,
                const std::vector<std::vector<std::uint8_t>>* action_override) {
  rt::MappedFile file;
  if (!file.open(path.c_str())) {
    std::snprintf(report.error, sizeof report.error, "cannot read '%s': %s", path.c_str(), std::strerror(file.error_number()));
    return false;
  }
  rt::Replayer replayer;
  if (replayer.open(file.data(), file.size(), report) != rt::LogOpenStatus::kOk) {
    std::snprintf(report.error, sizeof report.error, "'%s' is not a readable flight log", path.c_str());
    return false;
  }
  rt::App* app = rt::AppRegistry::instance().create(report.config.app);
  if (app == nullptr) {
    std::snprintf(report.error, sizeof report.error, "the log was written by app '%s', which this tool lacks", report.config.app);
    return false;
  }
  char err[256];
  // The override is set on the film app for this configuration only (the registry hands out the
  // same app object every flight uses).
  film::app::FilmApp* film = std::strcmp(report.config.app, film::app::FilmApp::kName) == 0 ? &film_app() : nullptr;
  static film::app::ActionNetOverride override_view;
  const bool with_override = action_override != nullptr && !action_override->empty();
  if (with_override) {
    if (film == nullptr || app != film || !make_action_override(*action_override, override_view)) {
      std::snprintf(report.error, sizeof report.error, "substitute action networks need a film app log");
      return false;
    }
    film->set_action_override(&override_view);
  }
  // The models in use (model_set.hpp): a log flown with other models replays only with them.
  if (film != nullptr && app == film) film->set_models_override(models_override());
  const bool configured = app->configure_for_replay(report.config.app_config, report.config.app_config_size, err, sizeof err);
  if (with_override) film->set_action_override(nullptr);
  if (film != nullptr && app == film) film->set_models_override(nullptr);
  if (!configured) {
    std::snprintf(report.error, sizeof report.error, "%s", err);
    return false;
  }
  return replayer.run(*app, report);
}

JobResult run_imitation(const DemoInput& demo, const std::vector<std::uint8_t>& style_raw, const JobOptions& o,
                        const std::string& title) {
  JobResult r;
  r.log_path = o.out_dir + "/flight.log";
  FlightSetup setup;
  setup.style_file = style_raw;
  setup.scene_seed = o.scene_seed;
  setup.log_path = r.log_path;
  setup.framing_gain = o.framing_gain;
  setup.action_override = o.action_override;
  if (o.progress) setup.progress = [&](double t, double total) { o.progress("flying", t, total); };
  auto t0 = std::chrono::steady_clock::now();
  r.flight = fly(setup);
  r.fly_s = since(t0);
  if (!r.flight.ok) throw std::runtime_error("the flight could not run: " + r.flight.error);
  t0 = std::chrono::steady_clock::now();
  r.verdict = judge_capture(r.flight, demo.style.file, flown_thresholds(), o.label_styles.empty() ? nullptr : &o.label_styles);
  r.judge_s = since(t0);
  t0 = std::chrono::steady_clock::now();
  if (o.progress) o.progress("replaying the flight log", 0, 0);
  r.replay_identical = replay_log(r.log_path, r.replay, &o.action_override) && r.replay.mismatches == 0 &&
                       r.replay.digest == r.flight.digest;
  r.replay_s = since(t0);
  t0 = std::chrono::steady_clock::now();
  char digest[17];
  std::snprintf(digest, sizeof digest, "%016llx", static_cast<unsigned long long>(r.replay.digest));
  std::vector<std::pair<std::string, std::string>> facts = {
      {"demo", demo.description},
      {"scene seed", std::to_string(o.scene_seed)},
      {"models", models_description()},
      {"action network", o.action_override.empty()
                             ? std::string("shipped (one-shot, trained on the training set)")
                             : (o.action_label.empty() ? std::string("substitute") : o.action_label) + ", " +
                                   std::to_string(o.action_override.size()) + " network(s)"},
      {"flight", std::to_string(r.flight.flight_s) + " s simulated, " + std::to_string(r.flight.ticks) + " ticks"},
      {"safety at the end", film::to_string(r.flight.final_state)},
      {"deadline misses", std::to_string(r.flight.deadline_misses)},
      {"replay", std::to_string(r.replay.outputs) + " outputs, " + std::to_string(r.replay.mismatches) +
                     " mismatches, digest " + digest},
      {"live self-check", std::to_string(r.flight.stats.live_agree) + " of " + std::to_string(r.flight.stats.live_total) +
                              " snippets classified as the demo segment's style"},
  };
  r.files = write_flight_outputs(o.out_dir, title, demo, r.flight, r.verdict, facts, r.log_path);
  r.files_s = since(t0);
  return r;
}

}  // namespace imitfilm::imitation
