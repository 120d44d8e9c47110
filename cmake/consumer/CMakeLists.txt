# A project that uses an installed beem, as a user's would (see cmake/BeemConsumerTest.cmake).
cmake_minimum_required(VERSION 3.16)
project(beem_consumer LANGUAGES CXX)
find_package(beem REQUIRED)  # brings OpenCV along
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE beem::opencv_beem)
find_package(PkgConfig REQUIRED)
pkg_check_modules(BEEM REQUIRED IMPORTED_TARGET beem)
add_executable(consumer_pkgconfig consumer.cpp)
target_link_libraries(consumer_pkgconfig PRIVATE PkgConfig::BEEM)
