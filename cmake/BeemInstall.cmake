# Installation of the standalone build: the library, the public headers, a CMake package (beem,
# imported target beem::opencv_beem, which finds its OpenCV modules through find_dependency) and a
# pkg-config file (beem.pc). Inside an OpenCV tree, OpenCV's own install rules do this instead.
#
#   cmake --install build --prefix /opt/beem
#   find_package(beem) + target_link_libraries(app PRIVATE beem::opencv_beem)   # or
#   pkg-config --cflags --libs beem
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# As OpenCV 4 installs its own: <prefix>/include/opencv4/opencv2/...
set(BEEM_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/opencv4)
set(BEEM_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/beem)

install(TARGETS opencv_beem EXPORT beemTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${BEEM_INSTALL_INCLUDEDIR})
# Every public header, by directory: what the include folder holds is what is installed.
install(DIRECTORY ${BEEM_MODULE_DIR}/include/ DESTINATION ${BEEM_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/beem)

# The OpenCV modules the library links publicly are the components the package asks for.
get_target_property(_beem_link_libs opencv_beem LINK_LIBRARIES)
set(BEEM_OPENCV_COMPONENTS)
foreach(_lib ${_beem_link_libs})
  if(_lib MATCHES "^opencv_(.+)$")
    list(APPEND BEEM_OPENCV_COMPONENTS ${CMAKE_MATCH_1})
  endif()
endforeach()
string(REPLACE ";" " " BEEM_OPENCV_COMPONENTS "${BEEM_OPENCV_COMPONENTS}")

install(EXPORT beemTargets NAMESPACE beem:: DESTINATION ${BEEM_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/beemConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/beemConfig.cmake
                              INSTALL_DESTINATION ${BEEM_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/beemConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/beemConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/beemConfigVersion.cmake
        DESTINATION ${BEEM_INSTALL_CMAKEDIR})

# pkg-config: the prefix is found from the .pc file's own folder, so that an install moved with
# --prefix (or DESTDIR) still works.
file(RELATIVE_PATH BEEM_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" BEEM_PC_TO_PREFIX "${BEEM_PC_TO_PREFIX}")
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/beem.pc.in ${CMAKE_CURRENT_BINARY_DIR}/beem.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/beem.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The consumer test: install into the build folder, then configure, build and run a small project
# (cmake/consumer; not under test/, which an OpenCV tree globs recursively into opencv_test_beem)
# against that install, once through find_package(beem) and once through pkg-config.
if(BEEM_TESTS_ENABLED)
  add_test(NAME beem_install_consumer
           COMMAND ${CMAKE_COMMAND} -DBEEM_BINARY_DIR=${CMAKE_BINARY_DIR}
                   -DBEEM_CONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/cmake/consumer
                   -DBEEM_GENERATOR=${CMAKE_GENERATOR} -DBEEM_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                   -DBEEM_LIBDIR=${CMAKE_INSTALL_LIBDIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/BeemConsumerTest.cmake)
  set_tests_properties(beem_install_consumer PROPERTIES TIMEOUT 600)
endif()
