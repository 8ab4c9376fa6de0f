# The host command line as a whole (DESIGN.md section 11); each command's own behaviour is tested
# beside its area (tests/hal_dji, tests/film, tests/imitation, ...).
if(TARGET imitfilm)
  add_test(NAME imitfilm_cli.help COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/help_test.sh $<TARGET_FILE:imitfilm>)
endif()
