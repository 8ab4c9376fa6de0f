#pragma once
// The simulated detector behind the runtime's external-detector port: the ground-truth box of a
// frame with Gaussian noise on its centre and size, optional misses, clipped to the image
// (SCL-030..032). Deterministic from the seed (the sim's own Rng, the same on every standard
// library). Host only.

#include <cstdint>

#include "sim/groundtruth/frame_truth.hpp"
#include "sim/geometry/rng.hpp"

namespace imitfilm::sim {

struct DetectorConfig {
  double centre_sigma_frac = 0.03;  // centre noise sigma, as a fraction of the box height (each axis)
  double size_sigma_frac = 0.04;    // relative noise sigma of width and height (independently)
  double miss_probability = 0.0;    // a visible subject is not found
  std::uint64_t seed = 1;
};

// Box in pixels, centre and size (not top-left), clipped to the image.
struct Detection {
  bool found = false;
  double cx_px = 0, cy_px = 0, w_px = 0, h_px = 0;
};

class SimDetector {
 public:
  explicit SimDetector(const DetectorConfig& config);
  // Found only when truth.visible (and not missed, and the noisy box still overlaps the image).
  // Every call draws the same number of random values, so the stream does not depend on what
  // was visible.
  Detection detect(const FrameTruth& truth);

 private:
  DetectorConfig config_;
  Rng rng_;
  int width_px_, height_px_;
};

}  // namespace imitfilm::sim
