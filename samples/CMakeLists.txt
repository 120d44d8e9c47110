# Sample apps; each samples/<name>.cpp becomes the executable <name>, linked to the library and
# the evaluation kit (modules/beem/eval).
file(GLOB _beem_samples CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(_src ${_beem_samples})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE opencv_beem beem_eval_kit)
  target_compile_options(${_name} PRIVATE ${BEEM_WARNING_FLAGS})
  # The samples are built only standalone, so they may use C++17 (std::filesystem); the module's
  # own sources stay within OpenCV 4.6's C++11.
  set_target_properties(${_name} PROPERTIES CXX_STANDARD 17)
endforeach()
