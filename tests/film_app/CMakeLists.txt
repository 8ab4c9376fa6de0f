# Film app tests (film/app/README.md, FAPP-001..FAPP-033): flight-core only, so they also run for
# aarch64 under qemu. No OpenCV, no simulator. The property test's 100,000 cases took 0.12-0.21 s in
# release, 0.8-1.2 s under ASan+UBSan and 1.7 s under qemu-aarch64 here, so every build runs all of them.
imitfilm_add_gtest(film_app_tests
  SOURCES
    film_config_test.cpp
    dji_boundary_test.cpp
    setpoint_property_test.cpp
    film_app_test.cpp
  LIBS imitfilm_film_app imitfilm_board_host_sim)
