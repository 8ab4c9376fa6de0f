# Tests of the board binary's mission command (tools/flight/mission.cpp). The style file comes from
# the host tool, so this runs where both are built (not in the aarch64 build).
if(TARGET imitfilm AND TARGET imitfilm-flight AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME flight_cli.mission_refuses_bad_input
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/mission_bad_input_test.sh $<TARGET_FILE:imitfilm-flight>
                   $<TARGET_FILE:imitfilm>)
  add_test(NAME flight_cli.host_sim_mission_flies_and_replays
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/host_sim_mission_test.sh $<TARGET_FILE:imitfilm-flight>
                   $<TARGET_FILE:imitfilm>)
  # Real time (about 5 s of wall clock): run alone, so a loaded machine does not stall the pty.
  set_tests_properties(flight_cli.host_sim_mission_flies_and_replays PROPERTIES LABELS realtime RUN_SERIAL TRUE)
endif()
