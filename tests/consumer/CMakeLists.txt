# A project outside the tree that finds an installed glyphscan with find_package and links it.
cmake_minimum_required(VERSION 3.25)
project(glyphscan_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(glyphscan 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE glyphscan::glyphscan)
