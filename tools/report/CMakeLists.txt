# tools/report: the flight report (PNG plots drawn with OpenCV, one HTML page) and the side-by-side
# demo | captured video. Host only (OpenCV). See README.md.
add_library(imitfilm_report STATIC
  style_palette.cpp
  plot_canvas.cpp
  plot_probabilities.cpp
  plot_topdown.cpp
  plot_actions.cpp
  html_escape.cpp
  html_report.cpp
  side_by_side.cpp)
imitfilm_host_code(imitfilm_report)
target_link_libraries(imitfilm_report PUBLIC ${OpenCV_LIBS})
imitfilm_cli_link(imitfilm_report)
