# libFuzzer targets over the public API (scripts/fuzz.sh builds and runs them). The library is
# compiled with libFuzzer's coverage instrumentation, so that the fuzzer sees its branches.
target_compile_options(opencv_beem PRIVATE -fsanitize=fuzzer-no-link)

add_executable(fuzz_find_fundamental_beem fuzz_find_fundamental_beem.cpp)
target_link_libraries(fuzz_find_fundamental_beem PRIVATE opencv_beem)
target_compile_options(fuzz_find_fundamental_beem PRIVATE -fsanitize=fuzzer ${BEEM_WARNING_FLAGS})
target_link_options(fuzz_find_fundamental_beem PRIVATE -fsanitize=fuzzer)
