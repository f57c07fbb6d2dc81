crowdwalk_add_test(test_lexls SOURCES test_hierarchy.cpp test_io.cpp DEPENDS crowdwalk::lexls)
# Solver tests and their independent oracles (doc/solver-testing.md).
target_sources(test_lexls PRIVATE oracle.cpp random_hierarchy.cpp test_solver_oracles.cpp test_solver.cpp
               test_solver_data.cpp test_solver_dual.cpp test_solver_faults.cpp test_solver_degenerate.cpp
               test_solver_products.cpp test_solver_hard_set.cpp test_solver_factor.cpp)
# test_solver_products.cpp, test_solver_hard_set.cpp and test_solver_factor.cpp check private kernels of src/lexls bit for bit
# (against Eigen, and against the hard set's rotations one at a time).
target_include_directories(test_lexls PRIVATE ${PROJECT_SOURCE_DIR}/src/lexls)
# solve() never allocates once sized: counting malloc family, so a program of its own. Not in a
# sanitizer build, where AddressSanitizer interposes the same functions (doc/reliability.md).
if(NOT CROWDWALK_SANITIZE)
  crowdwalk_add_test(test_lexls_noalloc SOURCES test_no_alloc.cpp random_hierarchy.cpp DEPENDS crowdwalk::lexls)
endif()
# lexls_golden: every answer on a fixed problem set, bit for bit, to compare two versions (not a test).
add_executable(lexls_golden golden.cpp random_hierarchy.cpp)
target_link_libraries(lexls_golden PRIVATE crowdwalk::lexls crowdwalk_warnings)
