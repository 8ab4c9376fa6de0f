// imitfilm-flight: the board binary (statically linked for the TX2): the filming mission
// (--board NAME --style FILE, tools/flight/mission.cpp) and the runtime's commands.

#include <cstdio>
#include <cstring>

#include "rt/synthetic/synthetic_app.hpp"
#include "tools/common/command.hpp"
#include "tools/common/replay_cli.hpp"
#include "tools/common/runtime_cli.hpp"
#include "boards/tools/budget_cli.hpp"
#include "tools/flight/mission.hpp"

namespace {
void usage() {
  std::printf(
      "imitfilm-flight: ImitFilm board binary\n\n"
      "usage: imitfilm-flight --board tx2-m100|host-sim --style FILE [--log DIR] [--box x,y,w,h]\n"
      "       imitfilm-flight COMMAND [options]\n\n"
      "  --board ... --style FILE   fly the filming mission (imitfilm-flight --board x --help)\n\ncommands:\n"
      "  replay LOG [--json]   replay a flight log and compare every output\n"
      "  runtime [...]         run the runtime's synthetic task set (--realtime on the board's clock)\n"
      "  budget [...]          the budget sheet, the kernels timed on this machine (on the TX2: the factor's check)\n");
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0) {
    usage();
    return argc < 2 ? imitfilm::cli::kExitUsage : imitfilm::cli::kExitOk;
  }
  imitfilm::rt::synthetic::register_synthetic_app();
  imitfilm::flight::register_film_app_for_replay();
  if (std::strncmp(argv[1], "--", 2) == 0) return imitfilm::flight::run_mission(argc, argv);
  if (std::strcmp(argv[1], "replay") == 0) return imitfilm::cli::run_replay_command("imitfilm-flight replay", argc - 1, argv + 1);
  if (std::strcmp(argv[1], "budget") == 0) return imitfilm::boards::run_budget_sheet(argc - 1, argv + 1);
  if (std::strcmp(argv[1], "runtime") == 0) return imitfilm::cli::run_runtime_command("imitfilm-flight runtime", argc - 1, argv + 1);
  std::fprintf(stderr, "imitfilm-flight: error: unknown command '%s'; run 'imitfilm-flight --help'\n", argv[1]);
  return imitfilm::cli::kExitUsage;
}
