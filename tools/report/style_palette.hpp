// Colours of the report, named once. BGR (OpenCV order). The five style colours are the
// colour-blind-friendly "tab10" hues, far apart so that a reader (and the tests) can tell them apart.
#pragma once

#include <opencv2/core.hpp>

namespace imitfilm::report {

cv::Scalar style_color(int style);   // grey outside 0..4
cv::Scalar axis_color(int axis);     // x, y, z components of w and v: red, green, blue-ish; s: black

inline const cv::Scalar kDroneColor{180, 119, 31};    // blue
inline const cv::Scalar kSubjectColor{14, 127, 255};  // orange
inline const cv::Scalar kCutColor{110, 110, 110};     // grey
inline const cv::Scalar kGridColor{225, 225, 225};
inline const cv::Scalar kInkColor{20, 20, 20};        // axes, ticks, text
inline const cv::Scalar kWhite{255, 255, 255};

}  // namespace imitfilm::report
