crowdwalk_add_module(sim
  SOURCES reference_schedule.cpp scenario.cpp simulation.cpp run_metrics.cpp run_output.cpp
  DEPENDS crowdwalk::strategies crowdwalk::crowd
  PRIVATE_DEPENDS yaml-cpp nlohmann_json::nlohmann_json)
