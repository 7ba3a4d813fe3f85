# cmake --install <build> --prefix P: bin/shipmotion, the static layers and their exported
# targets, include/shipmotion/shipmotion.h (the public API; the rest of the headers stay
# private), share/shipmotion/scenarios/*.yaml, and lib/cmake/shipmotion/ with the package
# configuration: find_package(shipmotion 0.2 REQUIRED), then
# target_link_libraries(app PRIVATE shipmotion::shipmotion).
include(CMakePackageConfigHelpers)

set(shipmotion_install_targets shipmotion)
foreach(layer IN LISTS SHIPMOTION_LAYERS)
  list(APPEND shipmotion_install_targets shipmotion_${layer})
endforeach()
set(SHIPMOTION_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/shipmotion)

install(TARGETS ${shipmotion_install_targets} EXPORT shipmotionTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS shipmotion_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/include/shipmotion/shipmotion.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/shipmotion)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/shipmotion/scenarios
        FILES_MATCHING PATTERN "*.yaml")
install(EXPORT shipmotionTargets NAMESPACE shipmotion:: DESTINATION ${SHIPMOTION_CMAKE_INSTALL_DIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/shipmotionConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/shipmotionConfig.cmake
                              INSTALL_DESTINATION ${SHIPMOTION_CMAKE_INSTALL_DIR})
# SameMinorVersion: before 1.0 a minor release may change the API, so 0.2 accepts 0.2.x only
write_basic_package_version_file(${CMAKE_BINARY_DIR}/shipmotionConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/shipmotionConfig.cmake
              ${CMAKE_BINARY_DIR}/shipmotionConfigVersion.cmake
        DESTINATION ${SHIPMOTION_CMAKE_INSTALL_DIR})
