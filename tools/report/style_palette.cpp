#include "tools/report/style_palette.hpp"

#include "tools/report/flight_report.hpp"

namespace imitfilm::report {

const char* style_name(int i) {
  static const char* const kNames[kStyles] = {"fly-by", "fly-through", "follow", "orbiting", "super-dolly"};
  if (i < 0 || i >= kStyles) return "?";
  return kNames[i];
}

cv::Scalar style_color(int style) {
  static const cv::Scalar kColors[kStyles] = {
      {180, 119, 31},   // fly-by: blue #1f77b4
      {14, 127, 255},   // fly-through: orange #ff7f0e
      {44, 160, 44},    // follow: green #2ca02c
      {40, 39, 214},    // orbiting: red #d62728
      {189, 103, 148},  // super-dolly: purple #9467bd
  };
  if (style < 0 || style >= kStyles) return kCutColor;
  return kColors[style];
}

cv::Scalar axis_color(int axis) {
  switch (axis) {
    case 0: return {40, 39, 214};   // x: red
    case 1: return {44, 160, 44};   // y: green
    case 2: return {180, 119, 31};  // z: blue
    default: return kInkColor;
  }
}

}  // namespace imitfilm::report
