# Tests of the board binary's mission command (tools/flight/mission.cpp). The style file comes from
# the host tool, so this runs where both are built (not in the aarch64 build).
if(TARGET imitfilm AND TARGET imitfilm-flight AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME flight_cli.mission_refuses_bad_input
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/mission_bad_input_test.sh $<TARGET_FILE:imitfilm-flight>
                   $<TARGET_FILE:imitfilm>)
endif()
