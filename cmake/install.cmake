# Exported package: find_package(crowdwalk) gives crowdwalk::core, crowdwalk::lexls, ... (every
# module added with crowdwalk_add_module, collected in CROWDWALK_EXPORTED_TARGETS). Included by
# the top-level CMakeLists.txt after all modules. Checked by the ctest packaging_consumer.
include(CMakePackageConfigHelpers)

# Users of the package compile our headers (std::span, ...): they need C++20 too.
foreach(target IN LISTS CROWDWALK_EXPORTED_TARGETS)
  target_compile_features(${target} PUBLIC cxx_std_20)
endforeach()

install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# crowdwalk_warnings is linked as $<BUILD_INTERFACE:...> only: our warning flags are not exported.
install(TARGETS ${CROWDWALK_EXPORTED_TARGETS} EXPORT crowdwalkTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT crowdwalkTargets NAMESPACE crowdwalk:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/crowdwalk)
configure_package_config_file(cmake/crowdwalkConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/crowdwalkConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/crowdwalk)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/crowdwalkConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/crowdwalkConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/crowdwalkConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/crowdwalk)
