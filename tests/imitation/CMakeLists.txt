# Closed-loop imitation tests (tests/imitation/README.md): the safety fault matrix, replay, the
# 60 s no-allocation flight and `imitfilm imitate`'s bad input. Host only: they fly the simulator.
if(IMITFILM_HOST_TOOLS AND NOT CMAKE_CROSSCOMPILING AND TARGET imitfilm_imitation)
  add_library(imitfilm_imitation_test_fixture STATIC flight_fixture.cpp)
  imitfilm_host_code(imitfilm_imitation_test_fixture)
  target_link_libraries(imitfilm_imitation_test_fixture PUBLIC imitfilm_imitation imitfilm_sim_dataset imitfilm_rt)

  # IMT-001..IMT-014: one short flight per fault condition of DESIGN.md section 7, and a replay.
  imitfilm_add_gtest(imitation_fault_tests
    SOURCES fault_matrix_test.cpp
    LIBS imitfilm_imitation_test_fixture)

  # IMT-015: a fly-through passing over the subject keeps the clearance, on the simulator's truth.
  imitfilm_add_gtest(imitation_keep_out_tests
    SOURCES keep_out_test.cpp
    LIBS imitfilm_imitation_test_fixture
    LABELS slow)

  # IMT-020..IMT-022: 60 s simulated, sealed; the allocation hooks replace malloc/new for the
  # whole binary, so it is a binary of its own.
  imitfilm_add_gtest(imitation_alloc_tests
    SOURCES flight_alloc_test.cpp $<TARGET_OBJECTS:imitfilm_alloc_hooks>
    LIBS imitfilm_imitation_test_fixture
    LABELS slow)

  # IMT-040..IMT-042: the scratch baseline (an action network trained from scratch on the demo alone)
  # flies through film/app's action-network override and replays with it. Needs the trainer (libtorch).
  if(TARGET imitfilm_trainer)
    imitfilm_add_gtest(imitation_baseline_tests
      SOURCES scratch_baseline_test.cpp
      LIBS imitfilm_imitation_test_fixture imitfilm_trainer imitfilm_models_features)
  endif()

  # IMT-050..IMT-054, IMT-059: the demo segmentation on synthetic probability tables; IMT-055..IMT-058,
  # IMT-060: its cuts moved to where the framing changes, on synthetic foreground features (no flight).
  imitfilm_add_gtest(imitation_segmentation_tests
    SOURCES demo_segmentation_test.cpp framing_cut_test.cpp
    LIBS imitfilm_imitation)

  # IMT-070..IMT-074: the demo camera's action estimated from the motion field (synthetic fields);
  # IMT-076..IMT-079: the subject's orientation from its travel (synthetic tracks); IMT-075: both
  # against the labels of rendered demos.
  imitfilm_add_gtest(imitation_camera_motion_tests
    SOURCES demo_camera_motion_test.cpp demo_subject_orientation_test.cpp demo_camera_motion_render_test.cpp
    LIBS imitfilm_imitation_test_fixture imitfilm_models_features)

  # IMT-061: a mixed demo's later segments start from the new shot's action (a rendered demo, no flight).
  imitfilm_add_gtest(imitation_style_extract_tests
    SOURCES style_extract_test.cpp
    LIBS imitfilm_imitation_test_fixture imitfilm_models_features)

  # IMT-105: why a single-style closed-loop flight failed (hand-made verdicts, no flight).
  imitfilm_add_gtest(imitation_diagnosis_tests
    SOURCES flight_diagnosis_test.cpp
    LIBS imitfilm_imitation)

  # IMT-100..IMT-102: other models than the shipped ones (--models DIR): read, flown, replayed, refused.
  imitfilm_add_gtest(imitation_model_set_tests
    SOURCES model_set_test.cpp
    LIBS imitfilm_imitation_test_fixture imitfilm_models_features)

  # IMT-090..IMT-095: demo videos of other frame rates and picture sizes, as the models see them.
  # IMT-096..IMT-098: a detector's boxes for a demo video.
  imitfilm_add_gtest(imitation_demo_video_tests
    SOURCES demo_video_test.cpp demo_detections_test.cpp
    LIBS imitfilm_imitation_test_fixture)

  # IMT-030..IMT-036: bad input to `imitfilm imitate`: a clear error, never a flight.
  if(TARGET imitfilm)
    add_test(NAME imitation_cli_bad_input
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_imitate_bad_input_test.sh $<TARGET_FILE:imitfilm>
                     ${CMAKE_CURRENT_BINARY_DIR}/cli_work)
    # IMT-080..IMT-081: `imitfilm closed-loop --demo-input video` (one short flight from a video).
    add_test(NAME imitation_cli_closed_loop_video
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_closed_loop_video_test.sh $<TARGET_FILE:imitfilm>
                     ${CMAKE_CURRENT_BINARY_DIR}/closed_loop_video_work)
    # IMT-060..IMT-062: `imitfilm replay --action-override` (a scratch-baseline flight's log: the
    # baseline is trained, so only in builds with the trainer; the ASan build has none).
    if(TARGET imitfilm_trainer)
      add_test(NAME imitation_cli_replay_override
               COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_replay_override_test.sh $<TARGET_FILE:imitfilm>
                       ${CMAKE_CURRENT_BINARY_DIR}/replay_work)
    endif()
  endif()
endif()
