# The tools. Command-line plumbing (args, JSON, command table) is exception-free so the board binary
# shares it.
add_library(imitfilm_cli STATIC common/args.cpp common/json.cpp common/command.cpp common/replay_cli.cpp common/runtime_cli.cpp)
imitfilm_flight_core(imitfilm_cli)
target_link_libraries(imitfilm_cli PUBLIC imitfilm_rt imitfilm_rt_synthetic)

# Host-only libraries of the tools themselves (the flight report). They register with
# imitfilm_cli_link(), so they come before the property is read.
if(IMITFILM_HOST_TOOLS)
  foreach(_lib report imitation)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_lib}/CMakeLists.txt)
      add_subdirectory(${_lib})
    endif()
  endforeach()
endif()

# Libraries that host commands may need register themselves with imitfilm_cli_link(); see
# cmake/ImitfilmFlags.cmake.
get_property(_cli_libs GLOBAL PROPERTY IMITFILM_CLI_LIBS)

if(IMITFILM_HOST_TOOLS)
  # Every tools/imitfilm/cmd_*.cpp is one command; they are compiled into the executable itself (not
  # a library) so that their static registrars are kept by the linker.
  file(GLOB _cmd_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/imitfilm/*.cpp)
  add_executable(imitfilm ${_cmd_sources})
  imitfilm_host_code(imitfilm)
  target_link_libraries(imitfilm PRIVATE imitfilm_cli ${_cli_libs} Threads::Threads)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/flight/CMakeLists.txt)
  add_subdirectory(flight)
endif()
