if(NOT HAVE_EIGEN)
  ocv_module_disable(beem)  # the estimator's small dense algebra is written with Eigen
endif()
set(the_description "Balanced Exploration and Exploitation Model search for epipolar geometry")
# The module is the estimator and what a user calls (the API, the priors, descriptor matching, case
# files). The evaluation kit in eval/ is a static library of its own, for the tests and perf tests
# only; it brings calib3d and imgcodecs. ocv_define_module in its steps, so that the kit exists
# before the test targets that link it.
ocv_add_module(beem opencv_core opencv_flann opencv_features2d WRAP python)
ocv_glob_module_sources()
ocv_module_include_directories()
ocv_create_module()

# No fused multiply-adds the source does not write (see the standalone CMakeLists.txt).
set(BEEM_FP_FLAGS)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(BEEM_FP_FLAGS -ffp-contract=off)
endif()
target_compile_options(${the_module} PRIVATE ${BEEM_FP_FLAGS})

# The sample apps in samples/ (OpenCV's example_beem_<name> targets, with BUILD_EXAMPLES): they use
# the module and OpenCV only, and calib3d for USAC.
ocv_add_samples(opencv_calib3d opencv_imgproc)

set(beem_eval_kit_modules opencv_calib3d opencv_imgcodecs)
ocv_check_dependencies(${beem_eval_kit_modules})
if(OCV_DEPENDENCIES_FOUND AND (BUILD_TESTS OR BUILD_PERF_TESTS))
  add_subdirectory(eval)
  # OpenCV's module targets carry no include directories of their own: give the kit's users those
  # of the modules it uses.
  foreach(m ${the_module} ${beem_eval_kit_modules})
    foreach(d ${m} ${OPENCV_MODULE_${m}_DEPS})
      if(EXISTS "${OPENCV_MODULE_${d}_LOCATION}/include")
        target_include_directories(beem_eval_kit PUBLIC "${OPENCV_MODULE_${d}_LOCATION}/include")
      endif()
    endforeach()
  endforeach()
  ocv_add_accuracy_tests(beem_eval_kit ${beem_eval_kit_modules})
  ocv_add_perf_tests(beem_eval_kit ${beem_eval_kit_modules})
  foreach(target opencv_test_beem opencv_perf_beem)
    if(TARGET ${target})
      target_compile_options(${target} PRIVATE ${BEEM_FP_FLAGS})
    endif()
  endforeach()
endif()
