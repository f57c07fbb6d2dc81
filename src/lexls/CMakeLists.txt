crowdwalk_add_module(lexls
  SOURCES hierarchy.cpp settings.cpp result.cpp solver.cpp io.cpp
  DEPENDS crowdwalk::core)
