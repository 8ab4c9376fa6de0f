#pragma once
// Measures one job of each pipeline task, with the real kernels (or, for the film/app tasks, the
// functions the task calls) on synthetic inputs sized to the task's work bound (boards/README.md,
// BRD-030). A task without a probe would be reported as not measured (none today). Jobs far below
// the clock's resolution are timed in batches and divided (median and max are per job). Static
// storage only (two VGA pyramids, about 8 MiB; a 256 KiB flight-log ring); not re-entrant. The
// can_link probe opens one pipe, kept open.

#include <cstddef>
#include <cstdint>

namespace imitfilm::boards::probe {

struct Measurement {
  bool measured = false;
  double median_us = 0;     // median over the repetitions, of one job
  double max_us = 0;
  std::uint32_t work_done = 0;  // work units the measured job did, as the task counts them (<= the bound)
  const char* what = "";        // what was timed, in a few words (or why not)
  const char* path = "";        // which kernel path ran
};

// `task` indexes boards::kTaskDefs. reps >= 1.
Measurement measure(std::size_t task, int reps);

}  // namespace imitfilm::boards::probe
