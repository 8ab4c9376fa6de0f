# imitfilm-flight: the board binary. Flight-core only; statically linked when cross-compiling so it
# runs on L4T's older glibc.
# It links the allocation guard's hooks, so its runtime command can prove "no heap after init" on the
# board itself (and abort naming the call site in debug builds). Static glibc does not support
# replacing malloc piecemeal, so the static (cross) build hooks operator new only.
add_library(imitfilm_flight_alloc_hooks OBJECT ${PROJECT_SOURCE_DIR}/rt/alloc_hooks.cpp)
imitfilm_warnings(imitfilm_flight_alloc_hooks)
if(CMAKE_CROSSCOMPILING)
  target_compile_definitions(imitfilm_flight_alloc_hooks PRIVATE IMITFILM_HOOK_MALLOC=0)
endif()
add_executable(imitfilm-flight main.cpp mission.cpp $<TARGET_OBJECTS:imitfilm_flight_alloc_hooks>)
imitfilm_flight_core(imitfilm-flight)
target_link_libraries(imitfilm-flight PRIVATE imitfilm_cli imitfilm_rt imitfilm_rt_synthetic imitfilm_film_app
                      imitfilm_board_host_sim imitfilm_board_tx2_m100 imitfilm_budget_sheet imitfilm_hal_camera imitfilm_hal_can imitfilm_hal_serial)
if(CMAKE_CROSSCOMPILING)
  target_link_options(imitfilm-flight PRIVATE -static)
endif()
