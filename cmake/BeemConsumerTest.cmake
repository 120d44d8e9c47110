# Run by CTest (cmake -P): installs the build into <build>/consumer-test/install, then configures,
# builds and runs cmake/consumer against it. The consumer reads the aloe pair from the data folder.
set(_dir ${BEEM_BINARY_DIR}/consumer-test)
set(_prefix ${_dir}/install)
file(REMOVE_RECURSE ${_dir})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    string(REPLACE ";" " " _cmd "${ARGN}")
    message(FATAL_ERROR "failed (${_rc}): ${_cmd}")
  endif()
endfunction()

run(${CMAKE_COMMAND} --install ${BEEM_BINARY_DIR} --prefix ${_prefix})
set(ENV{PKG_CONFIG_PATH} ${_prefix}/${BEEM_LIBDIR}/pkgconfig)
run(${CMAKE_COMMAND} -S ${BEEM_CONSUMER_DIR} -B ${_dir}/build -G ${BEEM_GENERATOR}
    -DCMAKE_CXX_COMPILER=${BEEM_CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${_prefix})
run(${CMAKE_COMMAND} --build ${_dir}/build)

if(DEFINED ENV{BEEM_DATA_DIR})
  set(_data $ENV{BEEM_DATA_DIR})
elseif(DEFINED ENV{BEEM_CACHE_DIR})
  set(_data $ENV{BEEM_CACHE_DIR}/data)
else()
  set(_data $ENV{HOME}/.cache/beem/data)
endif()
run(${_dir}/build/consumer ${_data})
run(${_dir}/build/consumer_pkgconfig ${_data})
