crowdwalk_add_module(lexls
  SOURCES hierarchy.cpp settings.cpp result.cpp io_read.cpp io_write.cpp
          solver.cpp solver_workspace.cpp solver_hard_set.cpp solver_factor.cpp solver_level.cpp solver_warm.cpp
          solver_polish.cpp solver_dual.cpp solver_products.cpp
  DEPENDS crowdwalk::core)
