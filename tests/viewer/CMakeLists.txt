# The viewer (apps/crowdwalk/viewer, doc/viewer.md): reading run directories and the page
# (test_viewer); the page in headless Chromium and the still figure (viewer_test.py, which skips
# with exit code 77 when chromium or matplotlib is missing).
crowdwalk_add_test(test_viewer SOURCES test_run_data.cpp test_cmd_view.cpp
                   DEPENDS crowdwalk_viewer nlohmann_json::nlohmann_json)
target_compile_definitions(test_viewer PRIVATE CROWDWALK_EXE="$<TARGET_FILE:crowdwalk>")
add_dependencies(test_viewer crowdwalk)

foreach(check browser figure)
  if(EXISTS /usr/bin/python3)
    add_test(NAME viewer_${check}
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.py ${check}
              --crowdwalk $<TARGET_FILE:crowdwalk> --source ${PROJECT_SOURCE_DIR}
              --work ${CMAKE_CURRENT_BINARY_DIR}/viewer_${check})
  else()
    add_test(NAME viewer_${check} COMMAND sh -c "echo 'viewer_${check}: skipped: no /usr/bin/python3'; exit 77")
  endif()
  set_tests_properties(viewer_${check} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS viewer)
endforeach()
