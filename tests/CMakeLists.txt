find_package(GTest REQUIRED)
include(GoogleTest)

# crowdwalk_add_test(NAME SOURCES ... DEPENDS ...): one GoogleTest program per module folder.
function(crowdwalk_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest GTest::gtest_main crowdwalk_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    CROWDWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CROWDWALK_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(lexls)
foreach(module walking crowd strategies sim eval)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
add_subdirectory(apps)
add_subdirectory(viewer)

# The installed package as a user's project sees it: install this build into a temporary prefix,
# then configure, build and run tests/packaging (a separate project) against it.
add_test(NAME packaging_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/packaging
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/packaging -DCONFIG=$<CONFIG>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/packaging/run_consumer.cmake)
set_tests_properties(packaging_consumer PROPERTIES TIMEOUT 600 LABELS packaging)
