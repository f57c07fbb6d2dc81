# A consumer of the installed crowdwalk package, as a user's project would be: find_package, link
# crowdwalk::lexls, solve a 2-variable hierarchy. Built and run by the ctest "packaging_consumer"
# (tests/packaging/run_consumer.cmake); not part of the main build.
# It sets no C++ standard on purpose: the package must carry C++20 to its users.
cmake_minimum_required(VERSION 3.25)
project(crowdwalk_consumer LANGUAGES CXX)

find_package(crowdwalk 0.1 REQUIRED)

add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE crowdwalk::lexls)
