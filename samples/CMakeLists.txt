# Sample apps; each samples/<name>.cpp becomes the executable <name>.
file(GLOB _beem_samples CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(_src ${_beem_samples})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE opencv_beem)
  target_compile_options(${_name} PRIVATE ${BEEM_WARNING_FLAGS})
endforeach()
