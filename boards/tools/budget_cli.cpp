// The budget sheet command (boards/README.md, BRD-031), shared by imitfilm-budget-sheet and
// `imitfilm-flight budget` (which measures on the board itself): prints the budget sheet of every
// board and exits non-zero when a board's schedule is not schedulable (or, with --strict, when a
// task measured here costs more than its documented host cost).
//
//   imitfilm-budget-sheet [--board tx2-m100|host-sim|all] [--reps N] [--no-measure] [--strict]

#include <sys/utsname.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "boards/tools/budget_cli.hpp"

#include "boards/common/work_bounds.hpp"
#include "boards/host-sim/board.hpp"
#include "boards/tools/probe.hpp"
#include "boards/tools/sheet.hpp"
#include "boards/tx2-m100/board.hpp"

namespace {

namespace b = imitfilm::boards;

void usage(std::FILE* f) {
  std::fprintf(f,
               "usage: imitfilm-budget-sheet [--board tx2-m100|host-sim|all] [--reps N] [--no-measure] [--strict]\n"
               "  prints per task: group, work bound, host time measured with the real kernels, estimated board\n"
               "  time and budget; per group the rate-monotonic response time; and whether the board is schedulable.\n"
               "  exit 1: a board is not schedulable (or --strict and a measurement exceeds its documented cost)\n");
}

// "AMD EPYC (x86_64, 2 CPUs)": the first "model name" of /proc/cpuinfo and uname's machine.
void describe_machine(char* out, std::size_t size) {
  char model[128] = "unknown CPU";
  if (std::FILE* f = std::fopen("/proc/cpuinfo", "r")) {
    char line[256];
    for (int i = 0; i < 4096 && std::fgets(line, sizeof line, f) != nullptr; ++i) {
      if (std::strncmp(line, "model name", 10) == 0 || std::strncmp(line, "CPU part", 8) == 0) {
        const char* colon = std::strchr(line, ':');
        if (colon != nullptr) {
          std::snprintf(model, sizeof model, "%s", colon + 2);
          model[std::strcspn(model, "\n")] = '\0';
        }
        break;
      }
    }
    std::fclose(f);
  }
  utsname u{};
  uname(&u);
  std::snprintf(out, size, "%s (%s), one thread", model, u.machine);
}

}  // namespace

int imitfilm::boards::run_budget_sheet(int argc, char** argv) {
  const char* board = "all";
  int reps = 31;
  bool measure = true;
  bool strict = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0) {
      usage(stdout);
      return 0;
    } else if (std::strcmp(argv[i], "--board") == 0 && i + 1 < argc) {
      board = argv[++i];
    } else if (std::strcmp(argv[i], "--reps") == 0 && i + 1 < argc) {
      reps = std::atoi(argv[++i]);
      if (reps < 1 || reps > 101) {
        std::fprintf(stderr, "imitfilm-budget-sheet: error: --reps must be 1..101, got '%s'\n", argv[i]);
        return 2;
      }
    } else if (std::strcmp(argv[i], "--no-measure") == 0) {
      measure = false;
    } else if (std::strcmp(argv[i], "--strict") == 0) {
      strict = true;
    } else {
      std::fprintf(stderr, "imitfilm-budget-sheet: error: unknown argument '%s'; run with --help\n", argv[i]);
      return 2;
    }
  }
  const bool all = std::strcmp(board, "all") == 0;
  const bool tx2 = all || std::strcmp(board, b::tx2_m100::kName) == 0;
  const bool sim = all || std::strcmp(board, b::host_sim::kName) == 0;
  if (!tx2 && !sim) {
    std::fprintf(stderr, "imitfilm-budget-sheet: error: unknown board '%s'; boards: tx2-m100, host-sim, all\n", board);
    return 2;
  }

  static std::array<b::probe::Measurement, b::kTaskCount> m{};
  char machine[192];
  describe_machine(machine, sizeof machine);
  if (measure) {
    for (std::size_t i = 0; i < b::kTaskCount; ++i) m[i] = b::probe::measure(i, reps);
  } else {
    std::snprintf(machine, sizeof machine, "nothing (--no-measure)");
  }
  bool over = false;
  for (std::size_t i = 0; measure && i < b::kTaskCount; ++i) {
    const b::TaskDef& t = b::kTaskDefs[i];
    if (m[i].measured && m[i].work_done > 0) {
      const double scaled = m[i].median_us * t.work_bound / m[i].work_done;
      over = over || scaled > static_cast<double>(t.work_bound) * static_cast<double>(t.host_ps_per_unit) / 1e6;
    }
  }

  bool ok = true;
  const b::probe::Measurement* mp = measure ? m.data() : nullptr;
  if (tx2) ok = b::print_budget_sheet(stdout, b::tx2_m100::info(), mp, machine) && ok;
  if (sim) ok = b::print_budget_sheet(stdout, b::host_sim::info(), mp, machine) && ok;
  if (!ok) {
    std::fprintf(stderr, "imitfilm-budget-sheet: a board's schedule is not schedulable (see above): lower the work bounds, "
                         "move a group to another CPU or change the rates\n");
    return 1;
  }
  if (strict && over) {
    std::fprintf(stderr, "imitfilm-budget-sheet: --strict: a measured host time exceeds its documented cost\n");
    return 1;
  }
  return 0;
}
