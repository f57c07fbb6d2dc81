crowdwalk_add_test(test_crowd
  SOURCES test_generation.cpp test_crowd_io.cpp test_perception.cpp test_collision.cpp test_ucy.cpp test_allocations.cpp
          test_crowd_models.cpp test_orca.cpp test_social_force.cpp test_replay.cpp
  DEPENDS crowdwalk::crowd)
