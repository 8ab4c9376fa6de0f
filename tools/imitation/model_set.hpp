#pragma once
// Which trained models the host tools read demos with, fly and judge: the shipped ones compiled
// into the binary, or a set `imitfilm train` wrote (`--models DIR` of imitfilm style, imitate,
// closed-loop and replay), so a trained variant is flown and judged in closed loop without
// building it into the binary. One choice per process, made before the first demo is read: the
// style network that reads demos (style_extract.hpp), the style file's model digest, the flight
// and its replay (FilmApp::set_models_override), the judge of the footage and the scratch
// baseline's encoders all follow it. The flight binary (imitfilm-flight) flies the shipped models.

#include <cstdint>
#include <string>
#include <vector>

#include "film/app/film_app.hpp"

namespace imitfilm::imitation {

struct ModelSet {
  std::string dir;                  // empty: the shipped models
  std::vector<std::uint8_t> quant;  // DIR/quant.imfb as read (empty: the shipped models)
  std::uint64_t data_digest = 0;    // the training data's digest the blob names (0: see models_data_digest)
  std::uint32_t generation = 0;     // changes with every choice, so networks configured earlier reload
};

// Reads DIR/quant.imfb, checks it (CRC, version, shapes, the integer runtime configures every
// layer) and makes it the models in use. Throws std::runtime_error saying what is wrong and what
// to do; the models in use are then unchanged.
void use_models_from(const std::string& dir);
// Back to the shipped models.
void use_shipped_models();
const ModelSet& models_in_use();
// For FilmApp::set_models_override: nullptr while the shipped models are in use. Valid until the
// next use_models_from / use_shipped_models.
const film::app::ModelsOverride* models_override();
// Where the float models of the set in use are (the scratch baseline trains on their encoders):
// DIR/float.imfb, or "" for the shipped ones.
std::string float_models_path();
// The training data's digest the models in use name (their float.imfb and substitute action
// networks name the same).
std::uint64_t models_data_digest();
// "the shipped models" or "the models in DIR" (reports, errors).
std::string models_description();

// `--models DIR` as the host commands take it: nullptr keeps the shipped models; false, with `error`
// saying what is wrong, when the folder's models are refused.
bool choose_models(const char* dir_or_null, std::string& error);
inline constexpr const char* kModelsOptionHelp =
    "DIR: fly and judge with the models `imitfilm train --out DIR` wrote (its quant.imfb, and float.imfb for the scratch baseline) instead of the shipped ones";

}  // namespace imitfilm::imitation
