#pragma once
// One whole imitation job, as `imitfilm imitate` and `imitfilm demo` run it: the demo's style, the
// flight in a new scene with its flight log, the verdicts, the files, and the replay of the log
// (every output reproduced). Host only. Errors throw std::runtime_error saying what to do.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "rt/replay.hpp"
#include "tools/imitation/capture_eval.hpp"
#include "tools/imitation/flight_outputs.hpp"

namespace imitfilm::imitation {

// A demo from the simulator's labels file (NAME.json with its exact frames) or from a video and
// the subject's first box (x, y, w, h; required for a video). `actions`: where a labels file's
// initial actions come from (a video's are always estimated).
// A video may also come with a detector's boxes (`detections`, demo_detections.hpp; may be null),
// which can give the first box too.
DemoInput load_demo(const std::string& path, const double* box, DemoMotion motion = DemoMotion::kLabels,
                    const char* detections = nullptr);
// Only a style file: no frames, no curve.
DemoInput demo_from_style_file(const std::string& path, std::vector<std::uint8_t>& raw);
// The style file bytes of a demo's extraction.
std::vector<std::uint8_t> style_file_bytes(const film::StyleFile& f);

struct JobOptions {
  std::string out_dir;
  std::uint64_t scene_seed = 1;
  double framing_gain = 0.5;
  std::function<void(const char* phase, double t_s, double total_s)> progress;
  std::vector<int> label_styles;  // evaluation: the demo's true segment styles for the geometric judge
  // Substitute action networks for the flight and its replay (FlightSetup::action_override); empty:
  // the shipped one. `action_label` names them in the report ("scratch baseline").
  std::vector<std::vector<std::uint8_t>> action_override;
  std::string action_label;
};

struct JobResult {
  FlightResult flight;
  CaptureVerdict verdict;
  rt::ReplayReport replay{};
  bool replay_identical = false;
  std::string log_path;
  WrittenFiles files;
  double fly_s = 0.0, judge_s = 0.0, files_s = 0.0, replay_s = 0.0;
};

JobResult run_imitation(const DemoInput& demo, const std::vector<std::uint8_t>& style_raw, const JobOptions& options,
                        const std::string& title);

// Replays a flight log of the film app (or any registered app); fills `report`. False with the
// reason in report.error when it cannot run. A log flown with substitute action networks replays
// only with the same ones in `action_override` (the log names them by CRC-32 but does not carry
// them; without them, or with others, it is refused with the reason: film/app/README.md).
bool replay_log(const std::string& path, rt::ReplayReport& report,
                const std::vector<std::vector<std::uint8_t>>* action_override = nullptr);

}  // namespace imitfilm::imitation
