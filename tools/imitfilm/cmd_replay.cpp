// imitfilm replay LOG [--action-override FILE[,FILE...]] [--json]
//
// --action-override: a flight flown with substitute action networks (the scratch baseline of
// `imitfilm closed-loop`, mixed_K/baseline/) replays only with the same networks, which its log does
// not carry (film/app/README.md, "Substitute action networks"): name the blobs it flew, in segment
// order (closed-loop writes them beside the log as scratch_segmentI.imfb).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "film/app/film_app.hpp"
#include "models/blob/blob.hpp"
#include "rt/synthetic/synthetic_app.hpp"
#include "tools/common/command.hpp"
#include "tools/common/replay_cli.hpp"
#include "tools/imitation/imitation_flight.hpp"
#include "tools/imitfilm/apps.hpp"
#include "tools/imitfilm/file_bytes.hpp"

namespace {

namespace ti = imitfilm::imitation;

// The blobs and the view of them the film app holds while it configures (they must outlive it).
std::vector<std::vector<std::uint8_t>> g_blobs;
imitfilm::film::app::ActionNetOverride g_override;
bool g_override_set = false;

bool set_override(const char* value, const char* app_name, char* err, std::size_t n) {
  if (value == nullptr) return true;
  if (std::strcmp(app_name, imitfilm::film::app::FilmApp::kName) != 0) {
    std::snprintf(err, n, "--action-override applies to flight logs of the film app; this log is of '%s'", app_name);
    return false;
  }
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
  if (!g_override_set) return;
  auto& film = ti::film_app();
  film.set_action_override(nullptr);
  g_override_set = false;
  if (!configured && film.action_override_status() != imitfilm::film::app::ActionOverrideStatus::kOk) {
    std::snprintf(err, n, "--action-override refused: %s (network %zu of %zu; blob: %s)",
                  imitfilm::film::app::to_string(film.action_override_status()), film.action_override_entry() + 1,
                  g_blobs.size(), imitfilm::models::blob::to_string(film.action_override_blob_status()));
  }
}

const imitfilm::cli::ReplayOption kActionOverride{
    {"action-override", imitfilm::cli::OptionKind::kValue,
     "FILE[,FILE...]: the substitute action networks the flight flew (closed-loop's scratch_segmentI.imfb)"},
    set_override, clear_override};

int run(int argc, char** argv) {
  imitfilm::tools::register_apps();
  return imitfilm::cli::run_replay_command("imitfilm replay", argc, argv, &kActionOverride);
}
}  // namespace

IMITFILM_COMMAND("replay", "replay a flight log and compare every output (digest, deadline misses)", run);
