crowdwalk_add_module(core
  SOURCES error.cpp random.cpp
  DEPENDS Eigen3::Eigen)
