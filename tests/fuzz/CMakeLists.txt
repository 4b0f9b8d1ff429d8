# libFuzzer targets (clang only): configure with -DGLYPHSCAN_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++.
foreach(target fuzz_font fuzz_outline fuzz_text fuzz_curves fuzz_colr fuzz_diff)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE glyphscan_text glyphscan_tools)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# fuzz_font reads info's SFNT tables through their internal header (src/text/sfnt_tables.hpp).
target_include_directories(fuzz_font PRIVATE ${PROJECT_SOURCE_DIR}/src)
# fuzz_outline checks convert_outline against FreeType's own decomposition (the tests' oracle).
target_sources(fuzz_outline PRIVATE ../reference.cpp)
target_include_directories(fuzz_outline PRIVATE ..)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)  # reference.cpp's union reference
target_link_libraries(fuzz_outline PRIVATE PkgConfig::POLYCLIPPING)
# fuzz_colr wraps its input in tests/data/colr-v1.ttf's other tables.
target_compile_definitions(fuzz_colr PRIVATE GLYPHSCAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# fuzz_diff diffs its input against tests/data/diff-old.ttf.
target_compile_definitions(fuzz_diff PRIVATE GLYPHSCAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
