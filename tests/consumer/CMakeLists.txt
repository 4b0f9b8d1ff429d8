# Projects outside the tree that find an installed glyphscan with find_package and link it: the rasterizer
# alone, and the text component. The sources are the README's "Using the library" examples.
cmake_minimum_required(VERSION 3.25)
project(glyphscan_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(glyphscan 0.1 REQUIRED)
add_executable(glyph glyph.cpp)
target_link_libraries(glyph PRIVATE glyphscan::glyphscan)
find_package(glyphscan 0.1 REQUIRED COMPONENTS text)
add_executable(text text.cpp)
target_link_libraries(text PRIVATE glyphscan::text)
