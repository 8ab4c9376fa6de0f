# models/trainer (models/trainer/README.md). Host only.
#   imitfilm_trainer_data: embeddings, DTW, calibration and quantisation of trained models (no libtorch;
#                          `imitfilm eval` uses it, so it exists even when the trainer is off).
#   imitfilm_trainer:      the libtorch trainer; only trainer.cpp includes torch/torch.h (~20 s to compile).
#                          scratch.cpp (the scratch baseline's data and quantisation) has no libtorch;
#                          its training loop is in trainer.cpp.
if(TARGET imitfilm_models_features)
  add_library(imitfilm_trainer_data STATIC dtw.cpp embed.cpp calibrate.cpp rollout.cpp)
  imitfilm_host_code(imitfilm_trainer_data)
  target_link_libraries(imitfilm_trainer_data PUBLIC imitfilm_models_nets imitfilm_models_features)
  target_compile_definitions(imitfilm_trainer_data PUBLIC IMITFILM_HAVE_TRAINER_DATA=1
                             IMITFILM_SHIPPED_WEIGHTS_DIR="${PROJECT_SOURCE_DIR}/models/weights")
  imitfilm_cli_link(imitfilm_trainer_data)
  if(IMITFILM_TRAINER AND NOT CMAKE_CROSSCOMPILING)
    add_library(imitfilm_trainer STATIC trainer.cpp scratch.cpp)
    imitfilm_host_code(imitfilm_trainer)
    target_link_libraries(imitfilm_trainer PUBLIC imitfilm_trainer_data PRIVATE torch)
    target_compile_definitions(imitfilm_trainer PUBLIC IMITFILM_HAVE_TRAINER=1)
    imitfilm_cli_link(imitfilm_trainer)
  endif()
endif()
