# Standalone build of the beem module against the installed OpenCV 4.6.
# The same sources build inside an OpenCV source tree through modules/beem/CMakeLists.txt.
cmake_minimum_required(VERSION 3.16)
project(beem VERSION 0.1.0 LANGUAGES CXX)

# OpenCV 4.6 builds its modules as C++11; the standalone build uses the same standard so that
# code that builds here also builds in-tree.
set(CMAKE_CXX_STANDARD 11)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BEEM_WARNINGS_AS_ERRORS "Treat compiler warnings in project code as errors" OFF)
option(BEEM_BUILD_TESTS "Build opencv_test_beem and opencv_perf_beem (needs the OpenCV source for ts)" ON)
option(BEEM_BUILD_SAMPLES "Build the sample apps" ON)
include(cmake/Sanitizers.cmake)  # BEEM_SANITIZE, BEEM_BUILD_FUZZERS

find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs features2d flann calib3d)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

set(BEEM_WARNING_FLAGS -Wall -Wextra)
if(BEEM_WARNINGS_AS_ERRORS)
  list(APPEND BEEM_WARNING_FLAGS -Werror)
endif()
# No fused multiply-adds the source does not write, so that results do not depend on whether the
# compiler fuses them (-mfma, -march); modules/beem/CMakeLists.txt sets the same inside an OpenCV
# tree.
set(BEEM_FP_FLAGS)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(BEEM_FP_FLAGS -ffp-contract=off)
endif()

set(BEEM_MODULE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/modules/beem)
file(GLOB BEEM_SOURCES CONFIGURE_DEPENDS ${BEEM_MODULE_DIR}/src/*.cpp)
add_library(opencv_beem SHARED ${BEEM_SOURCES})
target_include_directories(opencv_beem PUBLIC $<BUILD_INTERFACE:${BEEM_MODULE_DIR}/include>
                                              $<BUILD_INTERFACE:${OpenCV_INCLUDE_DIRS}>)
# The library needs only these; calib3d and imgcodecs are for the evaluation kit.
target_link_libraries(opencv_beem PUBLIC opencv_core opencv_flann opencv_features2d PRIVATE Eigen3::Eigen)
# CV_EXPORTS only marks symbols visible when CVAPI_EXPORTS is defined (an OpenCV build does it).
target_compile_definitions(opencv_beem PRIVATE CVAPI_EXPORTS)
target_compile_options(opencv_beem PRIVATE ${BEEM_WARNING_FLAGS} ${BEEM_FP_FLAGS})
set_target_properties(opencv_beem PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                                             VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

if(BEEM_BUILD_SAMPLES OR BEEM_BUILD_TESTS)
  add_subdirectory(modules/beem/eval)
endif()

if(BEEM_BUILD_SAMPLES)
  add_subdirectory(samples)
endif()

set(BEEM_TESTS_ENABLED OFF)
if(BEEM_BUILD_TESTS)
  include(cmake/OpenCVTs.cmake)  # sets BEEM_TESTS_ENABLED when it finds OpenCV's ts source
endif()
if(BEEM_TESTS_ENABLED)
  enable_testing()
  file(GLOB BEEM_TEST_SOURCES CONFIGURE_DEPENDS test/*.cpp)
  add_executable(opencv_test_beem ${BEEM_TEST_SOURCES})
  # Eigen for the tests that include the solver's header-only internals (as OpenCV's own tests
  # include their module's src/ headers); in an OpenCV tree every target already has it.
  target_link_libraries(opencv_test_beem PRIVATE opencv_beem beem_eval_kit beem_opencv_ts Eigen3::Eigen)
  target_compile_options(opencv_test_beem PRIVATE ${BEEM_WARNING_FLAGS} ${BEEM_FP_FLAGS})

  file(GLOB BEEM_PERF_SOURCES CONFIGURE_DEPENDS perf/*.cpp)
  add_executable(opencv_perf_beem ${BEEM_PERF_SOURCES})
  target_link_libraries(opencv_perf_beem PRIVATE opencv_beem beem_eval_kit beem_opencv_ts)
  target_compile_options(opencv_perf_beem PRIVATE ${BEEM_WARNING_FLAGS} ${BEEM_FP_FLAGS})

  add_test(NAME opencv_test_beem COMMAND opencv_test_beem)
  # The scoring loops have a copy compiled for AVX2, taken at run time where the CPU has it; this
  # run takes the baseline copy (OpenCV's OPENCV_CPU_DISABLE), so that both are tested.
  add_test(NAME opencv_test_beem_baseline_cpu
           COMMAND opencv_test_beem --gtest_filter=BEEM_SiftSupport.*:BEEM_SupportScorer.*:BEEM_Estimator.*:BEEM_Solvers.*)
  set_tests_properties(opencv_test_beem_baseline_cpu PROPERTIES ENVIRONMENT "OPENCV_CPU_DISABLE=AVX2")
  # A short validation run keeps the perf tests from rotting: one sample each, sanity checks on.
  # It runs the whole grid (all its tests: every method, every N up to 10000, every part test), with
  # no filter: one sample each took about 15 s on the 2-core reference machine, the slowest test being
  # FM_RANSAC at N = 10000 and 10% inliers (1.4 s, all 10000 iterations). The inlier rates of the grid
  # are before the 0.8 ratio test, which roughly doubles them for the methods, so USAC stops early even
  # at 10%. Should it ever pass ~3 min, exclude cells with --gtest_filter here rather than drop tests.
  add_test(NAME opencv_perf_beem_validation
           COMMAND opencv_perf_beem --perf_min_samples=1 --perf_force_samples=1 --perf_verify_sanity
                   --perf_time_limit=0.5)
  set_tests_properties(opencv_test_beem opencv_perf_beem_validation PROPERTIES TIMEOUT 900)
endif()

# Each sample of modules/beem/samples once on aloe (exit 0 and its pictures written, PNGs of a
# non-zero size), and on a missing or unreadable image and a bad option (a non-zero exit, an error
# and the usage): cmake/BeemSampleTest.cmake.
if(BEEM_TESTS_ENABLED AND BEEM_BUILD_SAMPLES)
  set(_beem_vs_usac_pictures)
  foreach(m BEEM USAC_DEFAULT USAC_PARALLEL USAC_FM_8PTS USAC_FAST USAC_ACCURATE USAC_PROSAC USAC_MAGSAC)
    list(APPEND _beem_vs_usac_pictures beem_vs_usac_${m}.png)
  endforeach()
  set(_beem_two_view_pictures beem_two_view.png)
  set(_beem_two_view_out beem_two_view.png)
  set(_beem_vs_usac_out beem_vs_usac)
  foreach(_name beem_two_view beem_vs_usac)
    add_test(NAME beem_sample_${_name}
             COMMAND ${CMAKE_COMMAND} -DSAMPLE=$<TARGET_FILE:${_name}>
                     -DWORK_DIR=${CMAKE_BINARY_DIR}/sample-test/${_name} -DOUT=${_${_name}_out}
                     "-DPICTURES=${_${_name}_pictures}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/BeemSampleTest.cmake)
    set_tests_properties(beem_sample_${_name} PROPERTIES TIMEOUT 300)
  endforeach()
  # The A/B timing tool loads a build twice and must find the same F on every scene.
  add_test(NAME beem_ab_timing_same_build
           COMMAND beem_ab_timing --lib-a=$<TARGET_FILE:opencv_beem> --lib-b=$<TARGET_FILE:opencv_beem>
                   --sizes=100,300 --scenes=4 --reps=1)
  set_tests_properties(beem_ab_timing_same_build PROPERTIES PASS_REGULAR_EXPRESSION "\\| 100 \\|[^\n]* 4 of 4 \\|[\r\n]+\\| 300 \\|[^\n]* 4 of 4 \\|"
                       TIMEOUT 120)
endif()

include(cmake/BeemInstall.cmake)
include(cmake/BeemDoc.cmake)  # the `doc` target (Doxygen)
if(BEEM_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
