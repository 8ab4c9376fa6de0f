#pragma once
// Writes a whole dataset into a folder:
//   DIR/clips/NNNN_SPLIT_STYLE.{avi,y8,json}   one clip each (sim/dataset/clip_writer.hpp)
//   DIR/index.json                             written last (a dataset is complete exactly when it
//                                              exists): per-clip entries, per-style and per-split
//                                              counts and seconds, the dataset seed and scale.
// Clips are rendered by at most `threads` worker threads (2 by default: this project's CI machines
// have 2 cores).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/dataset/clip_writer.hpp"
#include "sim/dataset/dataset_plan.hpp"

namespace imitfilm::sim {

struct DatasetOptions {
  std::uint64_t seed = 1;
  int scale = 1;
  int threads = 2;
  double later_shot_share = 0.0;  // of the train clips (dataset_plan.hpp, plan_dataset)
  ClipWriteOptions clip;
  // Called after each clip (done, total), from the worker that finished it (serialised by a mutex).
  std::function<void(int, int)> progress;
};

struct DatasetSummary {
  std::vector<PlannedClip> plan;
  int clips_per_style[kStyleCount] = {};
  int train_per_style[kStyleCount] = {};
  int test_per_style[kStyleCount] = {};
  double seconds_per_style[kStyleCount] = {};
  double total_seconds = 0.0;
  long long frames = 0;
  double render_s = 0.0;  // summed over workers: frames / render_s is frames per second per core
  double wall_s = 0.0;
  std::string index_path;
};

// Throws std::runtime_error (no index.json is written) when any clip fails.
DatasetSummary write_dataset(const std::string& dir, const DatasetOptions& options);

// "clips/0007_train_fly-by.avi"
std::string clip_relative_path(const PlannedClip& c);

}  // namespace imitfilm::sim
