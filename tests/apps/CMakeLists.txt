# Runs the built crowdwalk program (its path is compiled in) and checks its output and exit codes.
crowdwalk_add_test(test_apps SOURCES test_cmd_solve.cpp test_cmd_run.cpp test_faults.cpp DEPENDS crowdwalk::lexls nlohmann_json::nlohmann_json)
target_compile_definitions(test_apps PRIVATE CROWDWALK_EXE="$<TARGET_FILE:crowdwalk>")
add_dependencies(test_apps crowdwalk)
# The Python scripts' column lists and doc/runs-columns.md against the declarations (crowdwalk columns).
if(EXISTS /usr/bin/python3)
  add_test(NAME columns_checked
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_columns.py --crowdwalk $<TARGET_FILE:crowdwalk>
            --source ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/columns_checked)
endif()
