find_package(doctest REQUIRED)
include(doctest)
add_executable(glyphscan_tests
  test_main.cpp
  reference.cpp
  test_raster.cpp
  test_flatten.cpp
  test_font.cpp
  test_support.cpp)
target_link_libraries(glyphscan_tests PRIVATE glyphscan doctest::doctest)
target_compile_definitions(glyphscan_tests PRIVATE GLYPHSCAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
doctest_discover_tests(glyphscan_tests)
