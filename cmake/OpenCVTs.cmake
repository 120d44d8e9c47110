# Builds OpenCV's test/perf harness (modules/ts), which Debian does not package, from Debian's own
# OpenCV source package, against the installed OpenCV libraries. No OpenCV code lives in this
# repository: OPENCV_SOURCE_DIR points at the unpacked source that scripts/setup.sh fetches.
if(DEFINED ENV{BEEM_CACHE_DIR})
  set(_beem_default_source "$ENV{BEEM_CACHE_DIR}/opencv-source")
else()
  set(_beem_default_source "$ENV{HOME}/.cache/beem/opencv-source")
endif()
set(OPENCV_SOURCE_DIR "${_beem_default_source}" CACHE PATH
    "Unpacked OpenCV ${OpenCV_VERSION} source tree (for modules/ts)")

set(_ts_dir "${OPENCV_SOURCE_DIR}/modules/ts")
if(NOT EXISTS "${_ts_dir}/src/ts.cpp")
  # The library and the samples still build; only the tests need ts.
  message(STATUS "beem: tests off, no OpenCV ts source in '${OPENCV_SOURCE_DIR}' (run scripts/setup.sh "
                 "or pass -DOPENCV_SOURCE_DIR=<unpacked opencv-${OpenCV_VERSION}> to build them)")
  return()
endif()
file(STRINGS "${OPENCV_SOURCE_DIR}/modules/core/include/opencv2/core/version.hpp" _v
     REGEX "#define CV_VERSION_(MAJOR|MINOR|REVISION) ")
string(REGEX REPLACE ".*MAJOR +([0-9]+).*MINOR +([0-9]+).*REVISION +([0-9]+).*" "\\1.\\2.\\3" _src_version "${_v}")
if(NOT _src_version VERSION_EQUAL OpenCV_VERSION)
  message(FATAL_ERROR "OpenCV source in '${OPENCV_SOURCE_DIR}' is ${_src_version}, "
                      "but the installed OpenCV is ${OpenCV_VERSION}; they must match.")
endif()

# ts includes three headers that an OpenCV build generates; empty ones are enough here.
set(_ts_gen "${CMAKE_BINARY_DIR}/opencv_ts_generated")
foreach(_h cvconfig.h cv_cpu_config.h opencv_tests_config.hpp)
  if(NOT EXISTS "${_ts_gen}/${_h}")
    file(WRITE "${_ts_gen}/${_h}" "")
  endif()
endforeach()

find_package(OpenCV ${OpenCV_VERSION} EXACT REQUIRED COMPONENTS core imgproc imgcodecs videoio highgui)
find_package(Threads REQUIRED)
file(GLOB _ts_sources "${_ts_dir}/src/*.cpp")
add_library(beem_opencv_ts STATIC ${_ts_sources})
target_compile_definitions(beem_opencv_ts PRIVATE __OPENCV_BUILD=1)
target_include_directories(beem_opencv_ts SYSTEM
  PUBLIC "${_ts_dir}/include" ${OpenCV_INCLUDE_DIRS} "${_ts_gen}"
  PRIVATE "${OPENCV_SOURCE_DIR}/modules/core/include")
target_compile_options(beem_opencv_ts PRIVATE -w)
set_target_properties(beem_opencv_ts PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(beem_opencv_ts PUBLIC opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio
                                            opencv_highgui Threads::Threads)
set(BEEM_TESTS_ENABLED ON)
