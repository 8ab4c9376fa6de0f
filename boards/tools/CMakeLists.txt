# The budget sheet (boards/README.md, BRD-030, BRD-031).
# imitfilm_budget_sheet: measurement probes (real kernels on synthetic inputs) and the printer;
# flight core, so the board binary can print the sheet with timings taken on the board itself.
# imitfilm_film_app (flight core too): the control, CAN link, camera-motion and health probes call
# the functions those tasks call (film/app, film/motion, film/safety, hal/can/dronecan, rt's log).
add_library(imitfilm_budget_sheet STATIC probe.cpp sheet.cpp budget_cli.cpp)
imitfilm_flight_core(imitfilm_budget_sheet)
target_link_libraries(imitfilm_budget_sheet PUBLIC imitfilm_board_common imitfilm_klt imitfilm_qnn imitfilm_hal_dji
                      imitfilm_hal_camera imitfilm_board_tx2_m100 imitfilm_board_host_sim
                      imitfilm_film_app)

add_executable(imitfilm-budget-sheet budget_sheet_main.cpp)
imitfilm_flight_core(imitfilm-budget-sheet)
target_link_libraries(imitfilm-budget-sheet PRIVATE imitfilm_budget_sheet imitfilm_board_tx2_m100 imitfilm_board_host_sim)

# `cmake --build BUILD --target budget-sheet` prints the sheet (on the host: measured here).
if(NOT CMAKE_CROSSCOMPILING)
  add_custom_target(budget-sheet
    COMMAND imitfilm-budget-sheet
    DEPENDS imitfilm-budget-sheet
    USES_TERMINAL
    COMMENT "Budget sheet of every board (boards/README.md)")
endif()
