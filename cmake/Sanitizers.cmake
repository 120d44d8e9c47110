# Sanitizer and fuzzer builds (scripts/sanitize.sh and scripts/fuzz.sh configure them, each in a
# build folder of its own; the fuzzer build with Debian's clang).
#
#   BEEM_SANITIZE       the -fsanitize= list for every target of the build, e.g. address,undefined.
#                       Any finding ends the program (no recovery), so CTest sees it as a failure.
#   BEEM_BUILD_FUZZERS  the libFuzzer targets of fuzz/ (clang only); the library gets libFuzzer's
#                       coverage instrumentation.
set(BEEM_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list for all targets (empty: none)")
option(BEEM_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)

if(BEEM_SANITIZE)
  add_compile_options(-fsanitize=${BEEM_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${BEEM_SANITIZE})
endif()
if(BEEM_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BEEM_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
