# Module eval: Monte Carlo sweeps over stored crowd sets, tidy runs.csv + manifest.json, merging
# shards, the report tables (doc/eval.md).

# The program version of every manifest: the project version and, when the source is a git
# checkout, `git describe --always --dirty --tags` taken at every build (cmake/git_version.cmake;
# at configure time it went stale as soon as a commit followed the configuration).
find_package(Git QUIET)
set(_version_cpp "${CMAKE_CURRENT_BINARY_DIR}/version.cpp")
add_custom_target(crowdwalk_version
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/version.cpp.in -DOUT=${_version_cpp}
          -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DPROJECT_VERSION=${PROJECT_VERSION} -DGIT=${GIT_EXECUTABLE}
          -P ${PROJECT_SOURCE_DIR}/cmake/git_version.cmake
  BYPRODUCTS "${_version_cpp}"
  COMMENT "crowdwalk version from git describe"
  VERBATIM)

crowdwalk_add_module(eval
  SOURCES sha256.cpp statistics.cpp run_spec.cpp run_record.cpp run_row.cpp sweep_spec.cpp grid.cpp journal.cpp
          manifest.cpp sweep.cpp merge.cpp fake_runner.cpp report.cpp cells.cpp sim_runner.cpp columns.cpp "${_version_cpp}"
  DEPENDS crowdwalk::sim crowdwalk::crowd crowdwalk::strategies
  PRIVATE_DEPENDS yaml-cpp nlohmann_json::nlohmann_json)
target_include_directories(crowdwalk_eval PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(crowdwalk_eval crowdwalk_version)
