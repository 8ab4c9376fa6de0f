# Tests of sim/closed_loop (host only: OpenCV, pty). Requirement ids SCL-xxx in sim/closed_loop/README.md.
if(IMITFILM_HOST_TOOLS AND NOT CMAKE_CROSSCOMPILING AND TARGET imitfilm_sim_closed_loop)
  imitfilm_add_gtest(sim_closed_loop_tests
    SOURCES drone_vehicle_test.cpp imitation_scene_test.cpp flown_track_test.cpp sim_detector_test.cpp
            closed_loop_e2e_test.cpp
    LIBS imitfilm_sim_closed_loop imitfilm_sim_stylecheck imitfilm_sim_dataset imitfilm_sim_fc imitfilm_hal_dji
         imitfilm_hal_serial)
endif()
