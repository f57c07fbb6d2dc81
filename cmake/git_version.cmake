# Writes the program version source at build time (run by the crowdwalk_version target of
# src/eval/CMakeLists.txt with -DIN=… -DOUT=… -DSOURCE_DIR=… -DPROJECT_VERSION=… -DGIT=…):
# `git describe --always --dirty --tags` of the source tree now, not when CMake configured it,
# so that a manifest names the commit (and dirtiness) the binary was really built from. OUT is
# rewritten only when the text changes, so an unchanged version recompiles nothing.
set(CROWDWALK_GIT_DESCRIBE "")
if(GIT AND EXISTS "${SOURCE_DIR}/.git")
  # GIT_OPTIONAL_LOCKS=0: reading the state never rewrites the index.
  execute_process(COMMAND ${CMAKE_COMMAND} -E env GIT_OPTIONAL_LOCKS=0 ${GIT} describe --always --dirty --tags
                  WORKING_DIRECTORY "${SOURCE_DIR}"
                  OUTPUT_VARIABLE CROWDWALK_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
configure_file("${IN}" "${OUT}.tmp" @ONLY)
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${OUT}.tmp" "${OUT}")
file(REMOVE "${OUT}.tmp")
