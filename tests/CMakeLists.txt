find_package(doctest REQUIRED)
add_executable(glyphscan_tests
  test_main.cpp
  reference.cpp
  test_raster.cpp
  test_distance.cpp
  test_lcd.cpp
  test_flatten.cpp
  test_font.cpp
  test_pipeline.cpp
  test_image.cpp
  test_cli.cpp
  test_formats.cpp
  test_compare.cpp
  test_curves.cpp
  test_draw.cpp
  test_inspect.cpp
  test_text.cpp
  test_text_stages.cpp
  test_hostile.cpp
  test_overlap.cpp
  test_paint.cpp
  test_report.cpp
  test_diff.cpp
  test_support.cpp)
find_package(ZLIB REQUIRED)
pkg_check_modules(BROTLI_ENC REQUIRED IMPORTED_TARGET libbrotlienc)  # to build a WOFF2 file in test_formats
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)  # the union reference (test-only)
target_include_directories(glyphscan_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)  # the library's private seams (raster/resolve.hpp)
target_link_libraries(glyphscan_tests PRIVATE glyphscan_text glyphscan_tools doctest::doctest ZLIB::ZLIB PkgConfig::BROTLI_ENC PkgConfig::POLYCLIPPING)
target_compile_definitions(glyphscan_tests PRIVATE GLYPHSCAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GLYPHSCAN_PEERS_BUILT=${GLYPHSCAN_PEERS_BUILT}
  GLYPHSCAN_EXE="$<TARGET_FILE:glyphscan_cli>" GLYPHSCAN_BENCH_EXE="$<TARGET_FILE:glyphscan_bench>")
add_dependencies(glyphscan_tests glyphscan_cli glyphscan_bench)
# Each doctest case is a ctest test (tests/cmake/doctest_labels.cmake, read at each ctest run from the binary's
# own listing): labelled fast (the whole unit suite, about 40 s on 2 cores: ctest -L fast) and by its stage,
# the file's TEST_SUITE ("fast-raster": ctest -L raster). Cases that run work on several threads are in the
# suite fast-threads, named in their declaration, so that the ThreadSanitizer run (.ci/sanitize: ctest -L
# threads) follows them through any rename. The other tests below are labelled python, browser, docs,
# package (with slow), limits and fonttools.
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/unit-tests.cmake CONTENT
  "set(TESTS_EXE \"$<TARGET_FILE:glyphscan_tests>\")\nset(TESTS_DIR \"${CMAKE_CURRENT_BINARY_DIR}\")\ninclude(\"${CMAKE_CURRENT_SOURCE_DIR}/cmake/doctest_labels.cmake\")\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/unit-tests.cmake)

# The installed library and its CMake package config work for another project (a plain build only: the
# consumer is not compiled with sanitizers).
if(NOT GLYPHSCAN_SANITIZE AND NOT GLYPHSCAN_TSAN)
add_test(NAME install_and_find_package
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install-test -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(install_and_find_package PROPERTIES LABELS "package;slow")
endif()

# Under an address-space limit: threads that cannot be started, and the colour glyph cache (tests/resource_limits.sh).
if(NOT GLYPHSCAN_SANITIZE AND NOT GLYPHSCAN_TSAN)
add_test(NAME resource_limits
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/resource_limits.sh $<TARGET_FILE:glyphscan_cli> ${PROJECT_SOURCE_DIR}/fonts/Cantarell-Regular.otf
          ${CMAKE_CURRENT_BINARY_DIR}/resource-limits.png ${PROJECT_SOURCE_DIR}/tests/data/colr-v0.ttf)
set_tests_properties(resource_limits PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} LABELS limits)
endif()

# The README stays true: every shell example in it runs, and every picture in it is what docs/readme-images.sh
# makes now (byte for byte; the overlap figures need Debian's python3-pil, from the set-up).
if(NOT GLYPHSCAN_SANITIZE AND NOT GLYPHSCAN_TSAN)
add_test(NAME readme_examples
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_examples.sh $<TARGET_FILE:glyphscan_cli> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/readme-examples)
add_test(NAME readme_images
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_images.sh $<TARGET_FILE:glyphscan_cli> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/readme-images)
set_tests_properties(readme_examples readme_images PROPERTIES LABELS docs)
endif()

# Embedded in a C++17 host with no build type, by add_subdirectory and by FetchContent (tests/embed.sh).
if(NOT GLYPHSCAN_SANITIZE AND NOT GLYPHSCAN_TSAN)
foreach(mode subdirectory fetch)
  add_test(NAME embed_${mode} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/embed.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/embed-${mode} ${mode})
  set_tests_properties(embed_${mode} PROPERTIES LABELS "package;slow")
endforeach()
endif()

# The man pages: one per command the binary has, each read by man(1) without a warning (tests/man_pages.sh).
if(TARGET glyphscan_man)
add_test(NAME man_pages COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/man_pages.sh $<TARGET_FILE:glyphscan_cli> ${PROJECT_BINARY_DIR}/man)
set_tests_properties(man_pages PROPERTIES LABELS docs)
endif()

# info's tables against fontTools' reading of every font the tests use (Debian's python3-fonttools).
if(NOT GLYPHSCAN_SANITIZE AND NOT GLYPHSCAN_TSAN)
add_test(NAME info_fonttools
  COMMAND ${GLYPHSCAN_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/info_fonttools.py $<TARGET_FILE:glyphscan_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(info_fonttools PROPERTIES LABELS fonttools)
endif()

# The report pages in a real browser (tests/browser): Debian's chromium driven by playwright-core, both
# from the set-up (.ci/install-deps). Alone, since it prints the page's load time.
if(NOT GLYPHSCAN_SANITIZE AND NOT GLYPHSCAN_TSAN)
find_program(GLYPHSCAN_NODE node)
find_program(GLYPHSCAN_CHROMIUM chromium)
if(GLYPHSCAN_NODE AND GLYPHSCAN_CHROMIUM AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/browser/node_modules/playwright-core)
add_test(NAME browser_report
  COMMAND ${GLYPHSCAN_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/report.test.mjs $<TARGET_FILE:glyphscan_cli>
          ${CMAKE_CURRENT_BINARY_DIR}/browser-report ${GLYPHSCAN_CHROMIUM})
set_tests_properties(browser_report PROPERTIES RUN_SERIAL TRUE LABELS browser)
else()
message(STATUS "browser_report test left out: it needs node, chromium and tests/browser/node_modules (bash .ci/install-deps)")
endif()
endif()

# The Python module against the CLI (tests/python, with pytest), when it is built; alone, since one test
# measures how much two threads beat one (printed, not asserted).
if(TARGET glyphscan_python)
add_test(NAME python COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
set_tests_properties(python PROPERTIES RUN_SERIAL TRUE LABELS python ENVIRONMENT
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GLYPHSCAN_EXE=$<TARGET_FILE:glyphscan_cli>;GLYPHSCAN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

# The house's rules on the tree: headers that stand alone without FreeType, includes that run one way.
add_test(NAME header_layers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/header_layers.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER})
set_tests_properties(header_layers PROPERTIES LABELS "package;fast")
