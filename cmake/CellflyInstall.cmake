# Install rules: the libraries, their public headers (<dir>/include only; the internal headers
# under <dir>/src stay out), the cellfly command, and a CMake package so that another project's
#   find_package(cellfly REQUIRED)
#   target_link_libraries(app PRIVATE cellfly::core)
# works after `cmake --install build --prefix P` and -DCMAKE_PREFIX_PATH=P.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(cellfly_libraries cellfly_geometry cellfly_core cellfly_verify)
set(cellfly_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/cellfly)

install(TARGETS ${cellfly_libraries} EXPORT cellflyTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(dir geometry core verify)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
# With BUILD_SHARED_LIBS the installed libraries find each other (a consumer's RUNPATH does not
# reach a library's own dependencies), and the installed command finds them.
set_target_properties(${cellfly_libraries} PROPERTIES INSTALL_RPATH "$ORIGIN")
if(TARGET cellfly)
  set_target_properties(cellfly PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
  install(TARGETS cellfly RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

install(EXPORT cellflyTargets NAMESPACE cellfly:: DESTINATION ${cellfly_cmake_dir})

# The bundled scenarios and trajectories, which the installed command finds beside itself
# (cli_support.cpp, scenarios_dir) for `cellfly demo` and `cellfly reproduce`.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/scenarios ${PROJECT_SOURCE_DIR}/examples/trajectories
        DESTINATION ${CMAKE_INSTALL_DATADIR}/cellfly)

# Static libraries carry their PRIVATE dependencies into the export as $<LINK_ONLY:...>
# (CGAL for geometry, Ipopt and NLopt for verify): the config finds them only then.
get_target_property(cellfly_library_type cellfly_core TYPE)
if(cellfly_library_type STREQUAL "STATIC_LIBRARY")
  set(CELLFLY_STATIC_LIBRARIES ON)
else()
  set(CELLFLY_STATIC_LIBRARIES OFF)
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/cellflyConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cellflyConfig.cmake
                              INSTALL_DESTINATION ${cellfly_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cellflyConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cellflyConfig.cmake ${PROJECT_BINARY_DIR}/cellflyConfigVersion.cmake
        DESTINATION ${cellfly_cmake_dir})
