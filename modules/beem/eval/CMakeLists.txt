# The evaluation kit: synthetic scenes, real scenes from the sample images (SIFT matching, labels
# from a disparity map, the chessboard rig), scoring and runMethod. The tests, the perf tests and
# the sample apps link it; it is a static library that is not installed, not in opencv2/beem.hpp and
# not wrapped. Both builds add this folder: the top-level CMakeLists.txt and, in an OpenCV tree,
# modules/beem/CMakeLists.txt, which set BEEM_WARNING_FLAGS and BEEM_FP_FLAGS.
file(GLOB BEEM_EVAL_KIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/src/*.cpp)
add_library(beem_eval_kit STATIC ${BEEM_EVAL_KIT_SOURCES})
target_include_directories(beem_eval_kit PUBLIC ${CMAKE_CURRENT_LIST_DIR}/include)
target_link_libraries(beem_eval_kit PUBLIC opencv_beem opencv_calib3d opencv_imgcodecs opencv_imgproc
                                           opencv_features2d opencv_core)
target_compile_options(beem_eval_kit PRIVATE ${BEEM_WARNING_FLAGS} ${BEEM_FP_FLAGS})
