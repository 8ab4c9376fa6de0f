#pragma once
// The libtorch trainer (models/trainer/README.md, TRN-001..TRN-012). Host only. This header does
// not include libtorch: only trainer.cpp does (one translation unit, about 20 s to compile).

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "models/features/clip_features.hpp"
#include "models/nets/float_models.hpp"

namespace imitfilm::models::trainer {

struct TrainConfig {
  std::uint64_t seed = 1;
  int threads = 2;             // torch::set_num_threads (this machine's 2 cores are shared)
  int ae_epochs = 12;
  int ae_batch = 128;
  int style_epochs = 60;
  int style_batch = 16;
  float style_crop_prob = 0.5f;        // chance that a training sequence is a random contiguous crop
  float style_switch_prob = 0.15f;      // chance that a sequence starts with another style (see README)
  int style_crops = 1;                 // sequences drawn from each video per epoch (each its own crop)
  float style_input_dropout = 0.0f;    // on the snippet embeddings, training only (0: off, as shipped)
  float style_feature_dropout = 0.0f;  // on the classifier input, training only (0: off, as shipped)
  int action_epochs = 30;
  int action_batch = 256;
  int action_partners = 6;     // style videos paired with each content video
  int action_rollout_rounds = 0;    // Data-as-Demonstrator rounds after the teacher-forced epochs (README; 0: off, as shipped)
  int action_rollout_epochs = 8;    // epochs on the aggregate after each round
  float action_input_noise = 0.0f;  // Gaussian noise on a_t, share of each component's spread (0: off)
  float action_s_weight = 1.0f;     // weight of s's error in the action loss (1: the paper's norm)
  float lambda_style = 0.7f;   // weight of the style-snippet term (paper: 0.7)
  float attention_lambda = 0.01f;
  double lr = 1e-3;            // Adamax (paper)
};

// Small epochs for the CI end-to-end test.
TrainConfig tiny_config(std::uint64_t seed);

struct StageLog {
  std::string stage;
  int epochs = 0;
  double final_loss = 0.0;
  double wall_s = 0.0;
};

struct TrainReport {
  std::vector<StageLog> stages;
  double wall_s = 0.0;
  int train_videos = 0;        // including flipped copies
  int train_snippets = 0;
  int action_tuples = 0;
};

// (stage, epoch 1-based, epochs, mean loss of that epoch)
using ProgressFn = std::function<void(const std::string&, int, int, double)>;

// Trains every model from the training clips (unflipped; flipping is done here). The returned
// float models are the trained weights with the input normalisation folded into the encoders.
std::unique_ptr<nets::FloatModels> train_all(const std::vector<features::ClipFeatures>& train, const TrainConfig& cfg,
                                             TrainReport& report, const ProgressFn& progress = {});

// Trains the two action networks again (with cfg) on the embeddings that `from`'s encoders give the
// training clips; every other network is `from`'s. The action stage seeds its own generators, so on
// the models of a full run with the same cfg this returns that run's models exactly.
std::unique_ptr<nets::FloatModels> retrain_actions(const std::vector<features::ClipFeatures>& train,
                                                   const nets::FloatModels& from, const TrainConfig& cfg,
                                                   TrainReport& report, const ProgressFn& progress = {});

// libtorch forward passes of the same nets on the same weights, for the parity test (TRN-012):
// the maximum absolute difference to the float reference over up to max_videos clips, per net.
struct ParityResult {
  double fg_encoder = 0, bg_encoder = 0, style_probs = 0, style_feature = 0, action = 0, baselines = 0;
  int videos = 0;
  double max() const;
};
ParityResult torch_parity(const nets::FloatModels& m, const std::vector<features::ClipFeatures>& clips, int max_videos);

}  // namespace imitfilm::models::trainer
