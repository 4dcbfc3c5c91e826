# cmake --install: headers, static libraries, the osr program and an osrConfig.cmake so that
# find_package(osr) gives the imported target osr::osr.
include(CMakePackageConfigHelpers)

get_property(osr_libraries GLOBAL PROPERTY OSR_LIBRARIES)
install(TARGETS osr ${osr_libraries} EXPORT osrTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS osr_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/src/osr DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp" PATTERN "*_test*" EXCLUDE)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/config/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/osr/config)
install(EXPORT osrTargets NAMESPACE osr:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/osr)

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/osrConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/osrConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/osr)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/osrConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/osrConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/osrConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/osr)
