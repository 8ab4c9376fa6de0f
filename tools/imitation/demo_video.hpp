#pragma once
// A demo video as the models see it (DESIGN.md sections 4 and 10: 640x480 luma at 4 fps): the frames
// of a video of any size and frame rate of at least 4 fps, taken at the models' rate and scaled to
// their picture. Host only (OpenCV decodes the file). Errors throw std::runtime_error with a message
// that says what was wrong and what to do; one that starts "cannot read" is an I/O problem.
//
// - Frame rate: the frame nearest each quarter second (frame i = round(k x fps / 4) for k = 0, 1, ...)
//   is taken, the others skipped; a video below 4 fps is refused (repeating its frames would show
//   a camera that stops every frame). A file that states no rate is taken as 4 fps.
// - Size: a picture wider than 4:3 keeps its centre 4:3 part (a 16:9 one loses an eighth each side),
//   a taller one likewise; that part is scaled to 640x480. The subject's first box is given in the
//   video's own pixels and mapped the same way, so it must lie in that centre part.
// The lens is taken as the Zenmuse X3's (about 94 degrees across the diagonal of the 4:3 picture);
// footage from a much longer or wider lens reads its camera motion wrong.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace imitfilm::imitation {

struct DemoVideo {
  std::vector<cv::Mat> frames;  // 640x480, CV_8UC1, 4 fps
  double source_fps = 0.0;      // as the file states it (0: it states none; read as 4)
  int source_width = 0, source_height = 0;
  int source_frames = 0;        // frames decoded
  double crop_x = 0, crop_y = 0, crop_w = 0, crop_h = 0;  // the part of each source picture used

  // A box in the video's pixels (x, y, w, h, top-left) in the models' 640x480 picture.
  void to_model_box(const double source_box[4], double model_box[4]) const;
};

inline constexpr double kModelFps = 4.0;
inline constexpr int kMinSourceWidth = 160, kMinSourceHeight = 120;  // the 4:3 part, at least

DemoVideo read_demo_video(const std::string& path);

// The first box in the video's pixels, checked against the picture and mapped to the models'
// (at least kMinDemoBoxPx each way there, style_extract.hpp). Throws with the reason.
void demo_box_in_model_picture(const DemoVideo& video, const double source_box[4], double model_box[4]);

}  // namespace imitfilm::imitation
