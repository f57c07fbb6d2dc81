add_subdirectory(viewer)
add_executable(crowdwalk
  main.cpp
  cmd_solve.cpp
  cmd_run.cpp
  cmd_compare.cpp
  cmd_view.cpp
  cmd_sweep.cpp cmd_merge.cpp cmd_report.cpp cmd_columns.cpp)
target_link_libraries(crowdwalk PRIVATE crowdwalk::lexls crowdwalk::sim crowdwalk::eval crowdwalk_viewer CLI11::CLI11 nlohmann_json::nlohmann_json crowdwalk_warnings)
# crowdwalk report draws its plots with scripts/report/plots.py (from the source tree, or installed).
target_compile_definitions(crowdwalk PRIVATE CROWDWALK_REPORT_SCRIPTS="${PROJECT_SOURCE_DIR}/scripts/report")
install(TARGETS crowdwalk RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scripts/report/ DESTINATION ${CMAKE_INSTALL_DATADIR}/crowdwalk/report FILES_MATCHING PATTERN "*.py")

