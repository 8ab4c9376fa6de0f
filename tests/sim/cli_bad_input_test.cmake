# CLI bad input (CLI-001..CLI-004): clear error, non-zero exit, nothing complete-looking left.
# Run by ctest as: cmake -DIMITFILM=<binary> -DWORK=<folder> -P cli_bad_input_test.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

function(expect_fail what expect_code expect_text)
  execute_process(COMMAND ${IMITFILM} ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
  if(NOT rc EQUAL ${expect_code})
    message(FATAL_ERROR "${what}: exit ${rc}, expected ${expect_code}; stderr: ${err}")
  endif()
  string(FIND "${err}" "${expect_text}" pos)
  if(pos EQUAL -1)
    message(FATAL_ERROR "${what}: stderr does not say '${expect_text}': ${err}")
  endif()
endfunction()

# CLI-001: unknown style.
expect_fail("unknown style" 2 "unknown style 'spiral'" render --style spiral --seed 1 --out ${WORK}/a.avi)
# CLI-002: negative / zero duration.
expect_fail("negative duration" 2 "--duration must be within" render --style follow --seed 1 --duration -5 --out ${WORK}/a.avi)
expect_fail("no style" 2 "--style is required" render --seed 1 --out ${WORK}/a.avi)
expect_fail("bad scale" 2 "--scale must be" dataset --out ${WORK}/ds --scale 0)
expect_fail("bad later-shot share" 2 "--later-shots must be a share 0-1" dataset --out ${WORK}/ds --later-shots 1.5)
# CLI-003: unwritable output folder (a path below a regular file).
file(WRITE ${WORK}/plain "x")
expect_fail("unwritable render" 3 "cannot create folder" render --style follow --seed 1 --out ${WORK}/plain/a.avi)
expect_fail("unwritable dataset" 3 "cannot create folder" dataset --out ${WORK}/plain/ds)
if(EXISTS ${WORK}/a.json OR EXISTS ${WORK}/ds/index.json)
  message(FATAL_ERROR "a failed command left a complete-looking file")
endif()
# CLI-004: a good render writes the three files and no temporary ones.
execute_process(COMMAND ${IMITFILM} render --style fly-by --seed 2 --duration 2 --out ${WORK}/ok.avi --json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "good render failed: ${err}")
endif()
foreach(f ok.avi ok.y8 ok.json)
  if(NOT EXISTS ${WORK}/${f})
    message(FATAL_ERROR "good render did not write ${f}")
  endif()
endforeach()
file(GLOB leftovers ${WORK}/.*)
if(leftovers)
  message(FATAL_ERROR "temporary files left: ${leftovers}")
endif()
string(FIND "${out}" "\"digest\"" pos)
if(pos EQUAL -1)
  message(FATAL_ERROR "render --json printed no digest: ${out}")
endif()
