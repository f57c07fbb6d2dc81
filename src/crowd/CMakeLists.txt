crowdwalk_add_module(crowd
  SOURCES crowd_settings.cpp crowd.cpp crowd_io.cpp crowd_set.cpp perception.cpp collision.cpp contact.cpp ucy.cpp
          neighbour_grid.cpp constant_velocity_model.cpp orca.cpp social_force.cpp reactive_crowd.cpp replay_crowd.cpp
          crowd_model_settings.cpp archetypes.cpp
  DEPENDS crowdwalk::core)
