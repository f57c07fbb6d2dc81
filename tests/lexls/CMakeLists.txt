crowdwalk_add_test(test_lexls SOURCES test_hierarchy.cpp DEPENDS crowdwalk::lexls)
