#pragma once
// The scratch baseline of the mixed-demo evaluation (paper Table 5: "Huang et al." 2019, which
// learns each filming style from scratch; models/trainer/README.md, TRN-030..TRN-033): the action
// network (MLP 1 + MLP 2, the shipped architecture and residual output) trained from random weights
// on the (o_t, a_t) -> a_{t+1} tuples of ONE demo segment, with no prior training data. Its inputs
// are what the proposed model sees of the same segment: the FG and BG embeddings of the shipped
// encoders and the segment's style feature v from the shipped style network; its targets are the
// demo camera's ground-truth actions from the simulator's labels (favourable to the baseline: a
// real demo would need estimated actions). Quantised with the shipped post-training quantiser,
// calibrated on that segment, into a quantised action blob (models/nets/quant_blob.hpp) that
// film/app's ActionNetOverride flies. Host only. This header does not include libtorch; the
// training loop is in trainer.cpp (the one libtorch translation unit).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "models/features/clip_features.hpp"
#include "models/nets/float_models.hpp"

namespace imitfilm::models::trainer {

struct ScratchConfig {
  std::uint64_t seed = 1;  // torch::manual_seed: the random initial weights
  int threads = 2;         // torch::set_num_threads (same seed and threads -> same bytes)
  int steps = 300;         // full-batch Adamax steps (a segment has tens of tuples)
  double lr = 3e-3;        // Adamax (betas 0.9 / 0.999), a little above the paper's 1e-3: see README
};

// The tuples of one segment: v is one row (the segment's), the others n rows each.
struct ScratchTuples {
  std::vector<float> v;                 // kStyleFeature
  std::vector<float> fg, bg, a, a1;     // n x 32, n x 64, n x 7 (a_t), n x 7 (a_{t+1})
  int n = 0;
};

// Snippets [s0, s1) of `demo` as a clip of their own (frames 4 s0 .. 4 (s1 - 1) + 8), so that the
// calibrator and the embeddings see that segment alone. Empty (frames 0) when the range is empty or
// outside the clip.
features::ClipFeatures segment_clip(const features::ClipFeatures& demo, int s0, int s1);

// Float reference embeddings (shipped encoders) of the segment clip, v = the float style network over
// all of its snippets, tuples (v, o_k, a_k) -> a_{k+1} for every snippet k with a successor.
ScratchTuples scratch_tuples(const nets::FloatModels& shipped, const features::ClipFeatures& segment);

struct ScratchResult {
  bool ok = false;
  std::string error;
  int tuples = 0;
  double initial_loss = 0.0, final_loss = 0.0;  // mean Euclidean error of a_{t+1} on the tuples
  double train_s = 0.0, quantize_s = 0.0;       // wall time
  std::unique_ptr<fl::ActionNetwork> net;       // the float weights
  std::vector<std::uint8_t> blob;               // the quantised action blob (its digest field = models_digest)
};

// Everything for one segment: tuples, training from random init, calibration on the segment,
// quantisation, the blob. `models_digest` names the encoders and style network the network will fly
// with (their models/nets style_models_digest: the style file's model digest; film/app checks it).
// Fails (ok false, error says why) for a segment of fewer than 2 snippets.
ScratchResult train_scratch_segment(const nets::FloatModels& shipped, std::uint64_t models_digest,
                                    const features::ClipFeatures& demo, int s0, int s1, const ScratchConfig& cfg);

// The libtorch loop (trainer.cpp): a randomly initialised action network (seeded), full-batch Adamax
// on the loss ||f(a_t, v, o_t) - a_{t+1}|| (the paper's first term; there is no second video to
// pair with). Writes the weights into `out`; returns the final loss, `initial_loss` the loss of
// the random weights. Throws std::runtime_error when t has no tuples.
double fit_scratch_action(const ScratchTuples& t, const ScratchConfig& cfg, fl::ActionNetwork& out, double& initial_loss);

// The float models in `path` (a float.imfb `imitfilm train` wrote); nullptr and `error` when
// unreadable. `digest` receives the blob's data digest.
std::unique_ptr<nets::FloatModels> load_float_models(const std::string& path, std::uint64_t& digest, std::string& error);
// The shipped float models (models/weights/float.imfb), the same way.
std::unique_ptr<nets::FloatModels> load_shipped_float_models(std::uint64_t& digest, std::string& error);

}  // namespace imitfilm::models::trainer
