# The packaging test (ctest "packaging_consumer"): install the current build into a fresh
# temporary prefix, then configure, build and run tests/packaging against that prefix only.
#   cmake -DBUILD_DIR=<crowdwalk build> -DCONSUMER_DIR=<tests/packaging> -DWORK_DIR=<scratch>
#         [-DCONFIG=Release] -P run_consumer.cmake
foreach(var BUILD_DIR CONSUMER_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_consumer.cmake: ${var} is not set")
  endif()
endforeach()
if(NOT CONFIG)
  set(CONFIG Release)
endif()

set(prefix "${WORK_DIR}/prefix")
set(consumer_build "${WORK_DIR}/consumer-build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "packaging test: ${step} failed (${rc}):\n${ARGN}\n${out}")
  endif()
  message(STATUS "packaging test: ${step}: ok")
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run("install into ${prefix}" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}" --config ${CONFIG})
# Only the temporary prefix may provide crowdwalk: the build tree's package registry and
# CROWDWALK-related variables of the caller are ignored.
run("configure the consumer" "${CMAKE_COMMAND}" -S "${CONSUMER_DIR}" -B "${consumer_build}"
    -DCMAKE_BUILD_TYPE=${CONFIG} "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
file(STRINGS "${consumer_build}/CMakeCache.txt" found REGEX "^crowdwalk_DIR:")
string(FIND "${found}" "${prefix}/" at)
if(NOT at GREATER -1)
  message(FATAL_ERROR "packaging test: the consumer found crowdwalk outside ${prefix}: ${found}")
endif()
run("build the consumer" "${CMAKE_COMMAND}" --build "${consumer_build}" --config ${CONFIG})
if(EXISTS "${consumer_build}/${CONFIG}/consumer")
  set(exe "${consumer_build}/${CONFIG}/consumer")
else()
  set(exe "${consumer_build}/consumer")
endif()
run("run the consumer" "${exe}")
message(STATUS "${last_output}")
