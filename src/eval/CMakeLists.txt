# Module eval: Monte Carlo sweeps over stored crowd sets, tidy runs.csv + manifest.json, merging
# shards, the report tables (doc/eval.md).

# The program version of every manifest: the project version and, when the source is a git
# checkout, `git describe` at configure time (GIT_OPTIONAL_LOCKS=0: reading never rewrites the index).
set(CROWDWALK_GIT_DESCRIBE "")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
  execute_process(COMMAND ${CMAKE_COMMAND} -E env GIT_OPTIONAL_LOCKS=0
                          ${GIT_EXECUTABLE} describe --always --dirty --tags
                  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                  OUTPUT_VARIABLE CROWDWALK_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
configure_file(version.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/version.cpp" @ONLY)

crowdwalk_add_module(eval
  SOURCES sha256.cpp statistics.cpp run_spec.cpp run_record.cpp run_row.cpp sweep_spec.cpp grid.cpp journal.cpp
          manifest.cpp sweep.cpp merge.cpp fake_runner.cpp report.cpp sim_runner.cpp "${CMAKE_CURRENT_BINARY_DIR}/version.cpp"
  DEPENDS crowdwalk::sim crowdwalk::crowd crowdwalk::strategies
  PRIVATE_DEPENDS yaml-cpp nlohmann_json::nlohmann_json)
target_include_directories(crowdwalk_eval PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
