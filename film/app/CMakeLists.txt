# film/app: the filming pipeline as one rt::App on the boards' task table (film/app/README.md).
add_library(imitfilm_film_app STATIC film_config.cpp shot_planner.cpp film_app.cpp link_tasks.cpp control_tasks.cpp vision_tasks.cpp)
imitfilm_flight_core(imitfilm_film_app)
target_link_libraries(imitfilm_film_app PUBLIC
  imitfilm_film_perception imitfilm_film_motion imitfilm_film_safety imitfilm_film_style imitfilm_film_features
  imitfilm_models_nets imitfilm_models_weights imitfilm_hal_dji imitfilm_hal_can imitfilm_hal_camera imitfilm_hal_replay
  imitfilm_hal_serial imitfilm_rt)
imitfilm_cli_link(imitfilm_film_app)
