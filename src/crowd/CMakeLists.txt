crowdwalk_add_module(crowd
  SOURCES crowd_settings.cpp crowd.cpp crowd_io.cpp crowd_set.cpp perception.cpp collision.cpp contact.cpp ucy.cpp
  DEPENDS crowdwalk::core)
