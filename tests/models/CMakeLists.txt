# tests/models: models/blob, models/nets (flight core: also aarch64 under qemu and the sanitizer
# build), models/features and the trainer (host only; the trainer test links libtorch but includes
# no torch header).
imitfilm_add_gtest(models_tests
  SOURCES blob_test.cpp int_networks_test.cpp
  LIBS imitfilm_models_nets)

if(NOT CMAKE_CROSSCOMPILING AND TARGET imitfilm_trainer_data)
  imitfilm_add_gtest(models_host_tests
    SOURCES features_test.cpp rollout_test.cpp
    LIBS imitfilm_trainer_data imitfilm_sim_dataset)
endif()

# Trains every model on a tiny simulated set (15 clips of 6 s), twice: about a minute on 2 cores.
if(NOT CMAKE_CROSSCOMPILING AND TARGET imitfilm_trainer)
  imitfilm_add_gtest(models_trainer_tests
    SOURCES trainer_test.cpp
    LIBS imitfilm_trainer imitfilm_sim_dataset
    LABELS slow
    TIMEOUT 600)
endif()

# TRN-030..TRN-033: the scratch baseline's trainer on a tiny synthetic segment (a few seconds).
if(NOT CMAKE_CROSSCOMPILING AND TARGET imitfilm_trainer)
  imitfilm_add_gtest(models_scratch_tests
    SOURCES scratch_test.cpp
    LIBS imitfilm_trainer)
endif()

# The shipped weights as the flight binary links them (generated constant arrays).
if(TARGET imitfilm_models_weights)
  imitfilm_add_gtest(models_weights_tests
    SOURCES shipped_weights_test.cpp
    LIBS imitfilm_models_weights)
  target_compile_definitions(models_weights_tests PRIVATE
    IMITFILM_SHIPPED_QUANT_BLOB="${PROJECT_SOURCE_DIR}/models/weights/quant.imfb")
endif()
