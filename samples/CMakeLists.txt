# The module's sample apps (modules/beem/samples/<name>.cpp, executable <name>): they use only the
# library and OpenCV, and build in an OpenCV tree as well (ocv_add_samples, BUILD_EXAMPLES), so
# they stay within OpenCV 4.6's C++11.
file(GLOB _beem_module_samples CONFIGURE_DEPENDS ${BEEM_MODULE_DIR}/samples/*.cpp)
foreach(_src ${_beem_module_samples})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE opencv_beem opencv_calib3d opencv_imgcodecs opencv_imgproc)
  target_compile_options(${_name} PRIVATE ${BEEM_WARNING_FLAGS})
endforeach()

# The project's tools in this folder (samples/<name>.cpp, executable <name>): benchmarks, case files,
# the prior's training. They link the evaluation kit (modules/beem/eval) as well and are built only
# standalone, so they may use C++17 (std::filesystem).
file(GLOB _beem_samples CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(_src ${_beem_samples})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE opencv_beem beem_eval_kit)
  target_compile_options(${_name} PRIVATE ${BEEM_WARNING_FLAGS})
  set_target_properties(${_name} PROPERTIES CXX_STANDARD 17)
endforeach()
# beem_ab_timing loads two builds of the library with dlopen.
target_link_libraries(beem_ab_timing PRIVATE ${CMAKE_DL_LIBS})
