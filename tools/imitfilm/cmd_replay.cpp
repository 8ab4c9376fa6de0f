// imitfilm replay LOG [--action-override FILE[,FILE...]] [--models DIR] [--json]
//
// --models: a flight flown with other models than the shipped ones (`--models DIR` of imitate or
// closed-loop) replays only with them (tools/imitation/model_set.hpp): name the same folder.
//
// --action-override: a flight flown with substitute action networks (the scratch baseline of
// `imitfilm closed-loop`, mixed_K/baseline/) replays only with the same networks; its log names them
// by their blobs' CRC-32s, not their bytes (film/app/README.md, "Substitute action networks"): name
// the blobs it flew, in segment order (closed-loop writes them beside the log as scratch_segmentI.imfb).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "film/app/film_app.hpp"
#include "models/blob/blob.hpp"
#include "rt/synthetic/synthetic_app.hpp"
#include "tools/common/command.hpp"
#include "tools/common/replay_cli.hpp"
#include "tools/imitation/imitation_flight.hpp"
#include "tools/imitation/model_set.hpp"
#include "tools/imitfilm/apps.hpp"
#include "tools/common/file_bytes.hpp"

namespace {

namespace ti = imitfilm::imitation;

// The blobs and the view of them the film app holds while it configures (they must outlive it).
std::vector<std::vector<std::uint8_t>> g_blobs;
imitfilm::film::app::ActionNetOverride g_override;
bool g_override_set = false;

// False, with the reason in `err`, when `option` is given for a log of another app than the film app.
bool of_the_film_app(const char* option, const char* app_name, char* err, std::size_t n) {
  if (std::strcmp(app_name, imitfilm::film::app::FilmApp::kName) == 0) return true;
  std::snprintf(err, n, "--%s applies to flight logs of the film app; this log is of '%s'", option, app_name);
  return false;
}

bool set_override(const char* value, const char* app_name, char* err, std::size_t n) {
  if (value == nullptr) return true;
  if (!of_the_film_app("action-override", app_name, err, n)) return false;
  g_blobs.clear();
  const std::string list = value;
  std::size_t start = 0;
  while (start <= list.size()) {  // bounded: one pass over the list
    const std::size_t comma = list.find(',', start);
    const std::string path = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (path.empty()) {
      std::snprintf(err, n, "--action-override: empty file name in '%s' (give FILE[,FILE...])", value);
      return false;
    }
    g_blobs.emplace_back();
    errno = 0;
    if (!imitfilm::tools::read_file_bytes(path, g_blobs.back())) {
      std::snprintf(err, n, "cannot read action network '%s': %s", path.c_str(),
                    errno != 0 ? std::strerror(errno) : "read error");
      return false;
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (!ti::make_action_override(g_blobs, g_override)) {
    std::snprintf(err, n, "--action-override: %zu networks, at most %zu (one per style-file segment)", g_blobs.size(),
                  static_cast<std::size_t>(imitfilm::film::kMaxSegments));
    return false;
  }
  ti::film_app().set_action_override(&g_override);
  g_override_set = true;
  return true;
}

void clear_override(bool configured, char* err, std::size_t n) {
  using imitfilm::film::app::ActionOverrideStatus;
  auto& film = ti::film_app();
  if (!g_override_set) {
    // The log names the substitute networks it flew (their CRC-32s): say how to replay it.
    if (!configured && film.action_override_status() == ActionOverrideStatus::kNotGiven) {
      std::snprintf(err, n, "the log was flown with substitute action networks (the scratch baseline): replay it with "
                            "--action-override FILE[,FILE...], the blobs it flew (closed-loop wrote them beside the log "
                            "as scratch_segmentI.imfb)");
    }
    return;
  }
  film.set_action_override(nullptr);
  g_override_set = false;
  if (!configured && film.action_override_status() == ActionOverrideStatus::kNotTheFlown) {
    std::snprintf(err, n, "--action-override refused: %s",
                  imitfilm::film::app::to_string(film.action_override_status()));
    return;
  }
  if (!configured && film.action_override_status() != ActionOverrideStatus::kOk) {
    std::snprintf(err, n, "--action-override refused: %s (network %zu of %zu; blob: %s)",
                  imitfilm::film::app::to_string(film.action_override_status()), film.action_override_entry() + 1,
                  g_blobs.size(), imitfilm::models::blob::to_string(film.action_override_blob_status()));
  }
}

bool g_models_set = false;

bool set_models(const char* value, const char* app_name, char* err, std::size_t n) {
  if (value == nullptr) return true;
  if (!of_the_film_app("models", app_name, err, n)) return false;
  try {
    ti::use_models_from(value);
  } catch (const std::exception& e) {
    std::snprintf(err, n, "%s", e.what());
    return false;
  }
  ti::film_app().set_models_override(ti::models_override());
  g_models_set = true;
  return true;
}

void clear_models(bool configured, char* err, std::size_t n) {
  if (!g_models_set) {
    // A log flown with other models names them only by digest: say how to replay it.
    if (!configured && std::strstr(err, "model digest differs") != nullptr) {
      std::snprintf(err, n, "the log was flown with other models than the shipped ones: replay it with --models DIR (the "
                            "folder its flight was given)");
    }
    return;
  }
  auto& film = ti::film_app();
  film.set_models_override(nullptr);
  g_models_set = false;
  if (!configured && film.models_blob_status() != imitfilm::models::blob::BlobStatus::kOk) {
    std::snprintf(err, n, "--models refused: %s", imitfilm::models::blob::to_string(film.models_blob_status()));
  }
}

const imitfilm::cli::ReplayOption kReplayOptions[] = {
    {{"action-override", imitfilm::cli::OptionKind::kValue,
      "FILE[,FILE...]: the substitute action networks the flight flew (closed-loop's scratch_segmentI.imfb)"},
     set_override, clear_override},
    {{"models", imitfilm::cli::OptionKind::kValue,
      "DIR: the models the flight flew, when not the shipped ones (the folder given to imitate or closed-loop --models)"},
     set_models, clear_models},
};

int run(int argc, char** argv) {
  imitfilm::tools::register_apps();
  return imitfilm::cli::run_replay_command("imitfilm replay", argc, argv, kReplayOptions,
                                           sizeof kReplayOptions / sizeof kReplayOptions[0]);
}
}  // namespace

IMITFILM_COMMAND("replay", "replay a flight log and compare every output (digest, deadline misses)", run);
