add_subdirectory(viewer)
add_executable(crowdwalk
  main.cpp
  cmd_solve.cpp
  cmd_run.cpp
  cmd_compare.cpp
  cmd_view.cpp)
target_link_libraries(crowdwalk PRIVATE crowdwalk::lexls crowdwalk::sim crowdwalk_viewer CLI11::CLI11 nlohmann_json::nlohmann_json crowdwalk_warnings)
install(TARGETS crowdwalk RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

