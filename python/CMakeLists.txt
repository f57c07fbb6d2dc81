# The Python module `crowdwalk` (pybind11, for Debian's /usr/bin/python3 and numpy; doc/python.md).
# Built into ${CMAKE_CURRENT_BINARY_DIR}/crowdwalk/ beside the package's Python files, so that
# PYTHONPATH=<build>/python imports it; the pytest suite (python/tests) runs from ctest.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH
    "The Python the crowdwalk module is built for (Debian's, with python3-numpy and python3-pytest)")
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(NOT Python3_FOUND)
  message(FATAL_ERROR "CROWDWALK_BUILD_PYTHON=ON: expected Python 3 with its headers at ${Python3_EXECUTABLE} "
                      "(Debian: apt-get install python3-dev, or run scripts/install-deps.sh), got none; "
                      "or configure with -DCROWDWALK_BUILD_PYTHON=OFF")
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "CROWDWALK_BUILD_PYTHON=ON: expected pybind11's CMake package (Debian: apt-get install "
                      "pybind11-dev python3-pybind11, or run scripts/install-deps.sh), got none; "
                      "or configure with -DCROWDWALK_BUILD_PYTHON=OFF")
endif()
message(STATUS "crowdwalk Python module: ${Python3_EXECUTABLE} (Python ${Python3_VERSION}), pybind11 ${pybind11_VERSION}")

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/crowdwalk)
pybind11_add_module(crowdwalk_python
  src/module.cpp src/bind_lexls.cpp src/bind_sim.cpp src/bind_env.cpp src/tables.cpp)
target_link_libraries(crowdwalk_python PRIVATE crowdwalk::eval crowdwalk_warnings)
set_target_properties(crowdwalk_python PROPERTIES OUTPUT_NAME _crowdwalk LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The package's Python files, copied beside the extension at build time.
file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/crowdwalk/*.py)
set(copied "")
foreach(source IN LISTS package_sources)
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${package_dir}/${name}
                     DEPENDS ${source} VERBATIM)
  list(APPEND copied ${package_dir}/${name})
endforeach()
add_custom_target(crowdwalk_python_files ALL DEPENDS ${copied})
add_dependencies(crowdwalk_python crowdwalk_python_files)

if(CROWDWALK_BUILD_TESTS)
  # The C++ side of the bit-for-bit comparisons: solves LexLS files and prints the doubles' bits.
  add_executable(python_solve_reference tests/solve_reference.cpp)
  target_link_libraries(python_solve_reference PRIVATE crowdwalk::lexls crowdwalk_warnings)

  # One ctest per pytest file, so that ctest -j runs them side by side.
  file(GLOB test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file IN LISTS test_files)
    get_filename_component(stem ${test_file} NAME_WE)
    string(REGEX REPLACE "^test_" "" stem ${stem})
    add_test(NAME python_${stem}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider python/tests/test_${stem}.py
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python_${stem} PROPERTIES LABELS python TIMEOUT 600 ENVIRONMENT
      "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};CROWDWALK_EXE=$<TARGET_FILE:crowdwalk>;CROWDWALK_SOLVE_REFERENCE=$<TARGET_FILE:python_solve_reference>;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
