#pragma once
// The subject's boxes in a demo video from a detector outside ImitFilm (a person detector run over
// the footage, or boxes corrected by hand, as the paper's were): the video path's use of the front
// end's detector port (film/perception/front_end.hpp), so that a plain video's subject is found
// again after it has left the picture, and its box keeps its scale. Host only.
//
// File format (text, one detection per line; blank lines and lines starting with '#' are skipped):
//     time_s,x,y,w,h
// the time in seconds from the video's first frame, the box top-left and size in the video's own
// pixels. Times must increase. A frame of the models (4 fps, demo_video.hpp) takes the detection
// nearest its time within half a frame of the video (0.125 s at most); frames without one are
// tracked. A box is mapped like the picture (its centre 4:3 part scaled to 640x480) and clipped to
// it; one left under 1.5 px each way is not used. Errors throw std::runtime_error naming the file
// and line and saying what to do ("cannot read" first for an I/O problem).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tools/imitation/demo_video.hpp"

namespace imitfilm::imitation {

struct DemoDetections {
  std::vector<std::uint8_t> found;               // per frame of the models: 1 when a detection is used there
  std::vector<std::array<double, 4>> box;         // per frame: x, y, w, h in the models' 640x480 picture
  int lines = 0;                                  // detections in the file
  int used = 0;                                   // frames of the models that took one
};

inline constexpr int kMaxDetectionLines = 1000000;

DemoDetections read_demo_detections(const std::string& path, const DemoVideo& video);

}  // namespace imitfilm::imitation
