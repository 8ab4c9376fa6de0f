#pragma once
// The files of one imitation flight (tools/imitation/README.md, "Files"): the captured video, the
// demo/captured side-by-side video, the report (HTML with PNG plots) and the JSON summary fields.
// Host only.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "tools/imitation/capture_eval.hpp"
#include "tools/imitation/imitation_flight.hpp"
#include "tools/imitation/style_extract.hpp"

namespace imitfilm::imitation {

struct DemoInput {
  std::string description;           // "rendered orbiting demo, seed 1", "demo.mp4"...
  std::vector<cv::Mat> frames;       // the demo's frames (may be empty: only a style file was given)
  StyleExtraction style;             // its curve and segments (curve may be empty for a style file)
};

struct WrittenFiles {
  std::vector<std::pair<std::string, std::string>> files;  // (path, what it is)
};

// Writes DIR/captured.avi, DIR/side_by_side.avi (when the demo has frames) and DIR/report.html with
// its PNGs. `facts` go to the report's table. Throws std::runtime_error naming what failed.
WrittenFiles write_flight_outputs(const std::string& dir, const std::string& title, const DemoInput& demo,
                                  const FlightResult& flight, const CaptureVerdict& verdict,
                                  const std::vector<std::pair<std::string, std::string>>& facts,
                                  const std::string& log_path);

}  // namespace imitfilm::imitation
