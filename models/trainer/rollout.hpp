#pragma once
// The action network rolled out over a clip as the flight runs it (models/trainer/README.md,
// "Rollouts"): the flight's current action a_t is the network's own previous w and v, made what
// film/app's sanitize_action makes of them (w clamped to +-3 rad/s, a v longer than 1 shortened to
// unit length, non-finite parts 0), and the observed s (the tracked box). Used by the trainer's
// Data-as-Demonstrator rounds (TRN-007) and by `imitfilm eval`'s rollout error. No libtorch here.

#include <functional>

#include "models/nets/float_models.hpp"
#include "models/trainer/embed.hpp"

namespace imitfilm::models::trainer {

// The current action the flight feeds back after a prediction: `predicted` (7 values) made safe as
// above, with `observed_s` as its s. Writes 7 values to `a`.
void feed_back_action(const float* predicted, float observed_s, float* a);

// Rolls `net` out over the clip from its true a_0 with the style feature `v` (96 values): for every
// snippet k with a successor, visit(k, prediction of a_{k+1}) with the fed-back a_k as input.
void rollout_actions(const fl::ActionNetwork& net, const float* v, const VideoEmbeddings& clip,
                     const std::function<void(int k, const float* predicted)>& visit);

}  // namespace imitfilm::models::trainer
