# Projects outside the tree that find an installed glyphscan with find_package and link it, one program per
# library. The sources are the README's library examples.
cmake_minimum_required(VERSION 3.25)
project(glyphscan_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(glyphscan 0.1 REQUIRED COMPONENTS text)
add_executable(raster raster.cpp)
target_link_libraries(raster PRIVATE glyphscan::raster)
add_executable(glyph glyph.cpp)
target_link_libraries(glyph PRIVATE glyphscan::font)
add_executable(tools tools.cpp)
target_link_libraries(tools PRIVATE glyphscan::tools)
add_executable(text text.cpp)
target_link_libraries(text PRIVATE glyphscan::text)
