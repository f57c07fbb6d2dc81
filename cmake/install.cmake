# Exported package: find_package(crowdwalk) gives crowdwalk::core, crowdwalk::lexls, ...
include(CMakePackageConfigHelpers)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS ${CROWDWALK_EXPORTED_TARGETS} crowdwalk_warnings EXPORT crowdwalkTargets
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
