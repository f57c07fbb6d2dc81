crowdwalk_add_test(test_crowd
  SOURCES test_generation.cpp test_crowd_io.cpp test_perception.cpp test_collision.cpp test_ucy.cpp
          test_crowd_models.cpp test_orca.cpp test_social_force.cpp test_replay.cpp test_archetypes.cpp
  DEPENDS crowdwalk::crowd)
# The per-cycle calls allocate nothing: a counting global operator new, so a program of its own
# (the replacement would otherwise serve every test of test_crowd). Not in a sanitizer build:
# AddressSanitizer owns the allocator there and counts nothing for us (doc/reliability.md).
if(NOT CROWDWALK_SANITIZE)
  crowdwalk_add_test(test_crowd_noalloc SOURCES test_allocations.cpp DEPENDS crowdwalk::crowd)
endif()
