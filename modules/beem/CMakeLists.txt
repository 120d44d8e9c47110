if(NOT HAVE_EIGEN)
  ocv_module_disable(beem)  # the estimator's small dense algebra is written with Eigen
endif()
set(the_description "Balanced Exploration and Exploitation Model search for epipolar geometry")
ocv_define_module(beem opencv_core opencv_imgproc opencv_imgcodecs opencv_features2d opencv_flann opencv_calib3d WRAP python)
# No fused multiply-adds the source does not write (see the standalone CMakeLists.txt).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  foreach(target ${the_module} opencv_test_beem opencv_perf_beem)
    if(TARGET ${target})
      target_compile_options(${target} PRIVATE -ffp-contract=off)
    endif()
  endforeach()
endif()
