#pragma once
// Feature extraction from the simulator's dataset (sim/README.md): a clip is NAME.json (labels,
// format imitfilm-labels-1) plus its exact luma frames (NAME.y8 raw, or NAME.mkv FFV1). The
// background field is computed by kernels/klt on the rendered frames, never from ground truth.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "models/features/clip_features.hpp"
#include "sim/groundtruth/frame_truth.hpp"

namespace imitfilm::models::features {

// Extracts one clip. Throws std::runtime_error naming the file and the reason.
ClipFeatures extract_clip(const std::string& labels_path);

// The same features for frames that are not a file: a flight's captured frames with the ground
// truth of the flown trajectory (closed-loop evaluation). frame_at(i, out) writes frame i (640x480
// CV_8UC1), called once per frame in order. Throws std::runtime_error naming `name`.
ClipFeatures extract_frames(const std::vector<sim::FrameTruth>& frames, double fps,
                            const std::function<void(int, cv::Mat&)>& frame_at, const std::string& name);

struct DatasetFeatures {
  std::vector<ClipFeatures> clips;  // plan order (file-name order); no flipped copies
  std::uint64_t digest = 0;         // FNV-1a over every clip's name, style, split and feature bytes
  double extract_s = 0.0;           // wall time spent extracting (0 when every clip came from the cache)
  int cached = 0;                   // clips read back from the cache
};

struct LoadOptions {
  int threads = 2;                 // extraction workers (this machine has 2 cores)
  bool use_cache = true;           // DIR/.features-v1/NAME.bin, keyed by the clip's frame digest
  bool include_mixed = false;      // mixed-style clips carry no single style label: skipped by default
  std::function<void(int, int)> progress;  // (done, total), serialised
};

// Loads every single-style clip of DIR/clips/*.json. The split comes from the name
// (NNNN_train_STYLE / NNNN_test_STYLE). Throws std::runtime_error when DIR has no clips.
DatasetFeatures load_dataset(const std::string& dir, const LoadOptions& options = {});

// FNV-1a 64-bit, used for the training-data digest stored in model blobs.
std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = 1469598103934665603ull);

}  // namespace imitfilm::models::features
