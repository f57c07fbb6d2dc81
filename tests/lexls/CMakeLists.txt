crowdwalk_add_test(test_lexls SOURCES test_hierarchy.cpp test_io.cpp DEPENDS crowdwalk::lexls)
# The independent oracles of the solver tests (doc/solver-testing.md), checked against each other.
target_sources(test_lexls PRIVATE oracle.cpp random_hierarchy.cpp test_solver_oracles.cpp)
