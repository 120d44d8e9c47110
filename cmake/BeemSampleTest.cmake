# CTest driver for a sample of modules/beem/samples (the tests beem_sample_<name>):
#   cmake -DSAMPLE=<executable> -DWORK_DIR=<folder> -DPICTURES=<file;file...> -DOUT=<--out value>
#         -P BeemSampleTest.cmake
# 1. --help exits 0 and prints the usage.
# 2. A missing image, an unreadable one (a text file named .png) and an unknown detector each exit
#    non-zero, with an error on stderr and the usage.
# 3. On the default pair (aloe, from the data folder) the sample exits 0 and writes every file of
#    PICTURES (relative to WORK_DIR): each a PNG (signature and IHDR chunk) with a non-zero width and
#    height.
foreach(v SAMPLE WORK_DIR PICTURES OUT)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "BeemSampleTest.cmake: -D${v}= is required")
  endif()
endforeach()
get_filename_component(name "${SAMPLE}" NAME)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

execute_process(COMMAND "${SAMPLE}" --help RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "Usage:")
  message(FATAL_ERROR "${name} --help: exit ${rc}, expected 0 and the usage; output:\n${out}${err}")
endif()

file(WRITE "${WORK_DIR}/not-an-image.png" "this is text\n")
set(bad_1 "${WORK_DIR}/no-such-image.png" aloeR.jpg)
set(bad_2 aloeL.jpg "${WORK_DIR}/not-an-image.png")
set(bad_3 --detector=nonsense)
foreach(i 1 2 3)
  execute_process(COMMAND "${SAMPLE}" ${bad_${i}} "--out=${WORK_DIR}/bad" WORKING_DIRECTORY "${WORK_DIR}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0 OR NOT err MATCHES "error: " OR NOT out MATCHES "Usage:")
    message(FATAL_ERROR "${name} ${bad_${i}}: exit ${rc}, expected non-zero with an error and the usage; "
                        "stdout:\n${out}\nstderr:\n${err}")
  endif()
endforeach()

foreach(p ${PICTURES})
  file(REMOVE "${WORK_DIR}/${p}")
endforeach()
execute_process(COMMAND "${SAMPLE}" "--out=${OUT}" WORKING_DIRECTORY "${WORK_DIR}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${name} on aloe: exit ${rc}, expected 0; stderr:\n${err}")
endif()
foreach(p ${PICTURES})
  set(f "${WORK_DIR}/${p}")
  if(NOT EXISTS "${f}")
    message(FATAL_ERROR "${name} on aloe did not write ${f}")
  endif()
  file(SIZE "${f}" size)
  if(size LESS 33)  # the signature and the IHDR chunk alone take 33 bytes
    message(FATAL_ERROR "${name}: ${f} has ${size} bytes, too few for a PNG")
  endif()
  # The PNG signature, then the IHDR chunk: length 13, "IHDR", width and height (4 bytes each).
  file(READ "${f}" head LIMIT 24 HEX)
  string(SUBSTRING "${head}" 0 32 signature)
  string(SUBSTRING "${head}" 32 8 width)
  string(SUBSTRING "${head}" 40 8 height)
  if(NOT signature STREQUAL "89504e470d0a1a0a0000000d49484452" OR width STREQUAL "00000000"
     OR height STREQUAL "00000000")
    message(FATAL_ERROR "${name}: ${f} (${size} bytes) is not a PNG with a non-zero size (header ${head})")
  endif()
  message("${p}: ${size} bytes, PNG ${width} x ${height} (hex)")
endforeach()
