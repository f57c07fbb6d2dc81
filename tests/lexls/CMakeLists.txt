crowdwalk_add_test(test_lexls SOURCES test_hierarchy.cpp test_io.cpp DEPENDS crowdwalk::lexls)
