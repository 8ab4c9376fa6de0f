#pragma once
// The subject's orientation relative to the camera, estimated from a demo video (tools/imitation/
// README.md, "The subject's orientation from the video").
//
// The FG feature carries the upper-body orientation relative to the camera as (sin phi, cos phi),
// phi = 0 facing the camera (sim/README.md, "Orientation"). The simulator's labels have it; the
// paper used a pose estimator; on board the runtime takes it from the subject's filtered motion
// direction. A plain video has none, and taking the subject as always facing the camera reads most
// follows and orbits as super-dollies. This takes it, as the runtime does, from the subject's
// direction of travel, with the demo camera's own motion (demo_camera_motion.hpp) for what a drone
// has from its navigation: the camera's yaw (its yaw rate integrated), its direction and speed of
// travel in units of its height above the ground (the speed over height), the subject's feet on the
// ground where the box's bottom edge meets it (also in units of the camera's height). The scale
// cancels out of a direction, so neither the camera's height nor the subject's is needed.
//
// Host only; bounded loops.

#include <vector>

#include "tools/imitation/demo_camera_motion.hpp"

namespace imitfilm::imitation {

struct SubjectOrientation {
  std::vector<float> orient;          // frames x 2: (sin phi, cos phi)
  std::vector<unsigned char> known;   // per frame: from the subject's travel (else held, or facing)
};

// fg: frames x 6 (box centre x, y, width, height over the image size; the orientation is ignored),
// the camera's estimated motion over the same frames, the frame rate.
SubjectOrientation estimate_subject_orientation(const std::vector<float>& fg, const DemoCameraMotion& camera,
                                                int frames, double fps);
// The FG features' orientation (values 4 and 5 of each frame) replaced by that estimate.
void apply_estimated_orientation(std::vector<float>& fg, const DemoCameraMotion& camera, int frames, double fps);

}  // namespace imitfilm::imitation
