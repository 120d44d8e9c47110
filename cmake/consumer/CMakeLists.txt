# A project that uses an installed beem, as a user's would (see cmake/BeemConsumerTest.cmake).
cmake_minimum_required(VERSION 3.16)
project(beem_consumer LANGUAGES CXX)
find_package(beem REQUIRED)  # brings the OpenCV modules the library uses along
# The consumer reads its images itself: imgcodecs is its own dependency, not the library's.
find_package(OpenCV REQUIRED COMPONENTS imgcodecs)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE beem::opencv_beem opencv_imgcodecs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(BEEM REQUIRED IMPORTED_TARGET beem)
add_executable(consumer_pkgconfig consumer.cpp)
target_link_libraries(consumer_pkgconfig PRIVATE PkgConfig::BEEM opencv_imgcodecs)
