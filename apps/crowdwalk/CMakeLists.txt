add_executable(crowdwalk
  main.cpp
  cmd_solve.cpp
  cmd_run.cpp)
target_link_libraries(crowdwalk PRIVATE crowdwalk::lexls crowdwalk::sim CLI11::CLI11 nlohmann_json::nlohmann_json crowdwalk_warnings)
install(TARGETS crowdwalk RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
