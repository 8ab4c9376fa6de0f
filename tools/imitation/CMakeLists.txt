# tools/imitation: style extraction and the closed-loop imitation flight on the host-sim board, shared
# by `imitfilm style`, `imitfilm imitate`, `imitfilm demo`, the closed-loop evaluation and the tests.
# Host only (OpenCV, the simulator). See README.md.
add_library(imitfilm_imitation STATIC style_extract.cpp model_set.cpp demo_video.cpp demo_detections.cpp demo_camera_motion.cpp demo_subject_orientation.cpp demo_segmentation.cpp framing_cut.cpp imitation_flight.cpp capture_eval.cpp flight_diagnosis.cpp flight_outputs.cpp imitation_job.cpp)
imitfilm_host_code(imitfilm_imitation)
target_link_libraries(imitfilm_imitation PUBLIC
  imitfilm_film_app imitfilm_models_features imitfilm_models_weights imitfilm_board_host_sim
  imitfilm_sim_closed_loop imitfilm_sim_fc imitfilm_sim_render imitfilm_sim_can imitfilm_hal_can imitfilm_hal_serial
  imitfilm_sim_stylecheck imitfilm_report imitfilm_rt Eigen3::Eigen ${OpenCV_LIBS})
imitfilm_cli_link(imitfilm_imitation)
