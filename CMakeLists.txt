cmake_minimum_required(VERSION 3.25)
project(glyphscan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# A project that embeds glyphscan (add_subdirectory, FetchContent) keeps its own build type; built on its
# own, glyphscan is Release unless told otherwise.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GLYPHSCAN_SANITIZE "Build with -fsanitize=address,undefined,float-cast-overflow" OFF)
option(GLYPHSCAN_TSAN "Build with -fsanitize=thread (for the parallel paths)" OFF)
option(GLYPHSCAN_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
# What an embedding project does not get unless it asks: the tests, the Python module, the benchmark's
# peers, and the install rules.
option(GLYPHSCAN_TESTS "Build the doctest test suite" ${PROJECT_IS_TOP_LEVEL})
option(GLYPHSCAN_INSTALL "Make the install rules" ${PROJECT_IS_TOP_LEVEL})
option(GLYPHSCAN_TEXT "Build glyphscan::text (HarfBuzz, FriBiDi, ICU, fontconfig) and the glyphscan command when they are found" ON)

include(GNUInstallDirs)
find_package(Freetype REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)  # PNG compression in parallel bands (png.cpp)
find_package(PkgConfig REQUIRED)
# Text: HarfBuzz shaping, FriBiDi bidi, ICU line breaks and grapheme clusters, fontconfig family look-up
# (Debian packages). The rasterizer (glyphscan::glyphscan) needs none of them; the text library, the
# command, the Python module and the tests do.
if(GLYPHSCAN_TEXT)
  pkg_check_modules(TEXT_DEPS IMPORTED_TARGET harfbuzz fribidi icu-uc fontconfig)
  if(NOT TEXT_DEPS_FOUND)
    if(PROJECT_IS_TOP_LEVEL AND GLYPHSCAN_TESTS)
      message(FATAL_ERROR "glyphscan: the tests need HarfBuzz, FriBiDi, ICU and fontconfig (bash .ci/install-deps), or -DGLYPHSCAN_TEXT=OFF -DGLYPHSCAN_TESTS=OFF for the rasterizer alone")
    endif()
    message(STATUS "glyphscan: the rasterizer only (no HarfBuzz, FriBiDi, ICU or fontconfig: no glyphscan::text, no glyphscan command)")
    set(GLYPHSCAN_TEXT OFF)
  endif()
endif()
if(NOT GLYPHSCAN_TEXT AND GLYPHSCAN_TESTS)
  message(FATAL_ERROR "glyphscan: the tests need glyphscan::text (-DGLYPHSCAN_TEXT=ON)")
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 reports -Wrestrict for `"literal" + std::string` (a false positive, GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(GLYPHSCAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all)
endif()
if(GLYPHSCAN_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(GLYPHSCAN_FUZZ)
  # Every object is instrumented for coverage; the targets add the fuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- the libraries -----------------------------------------------------------
# Four libraries, each depending only on those before it (docs/design.md, "The house"), each with its
# sources in src/NAME/ and its headers in include/glyphscan/NAME/:
#   glyphscan::raster  geometry, Bezier segments, outlines, flattening, overlaps, the filler, images; no
#                      dependency at all (its headers need nothing but the C++20 library)
#   glyphscan::font    fonts through FreeType (the bridge: glyphscan/font/freetype.hpp), one glyph to
#                      pixels, PNG, colour glyphs (CBDT/sbix bitmaps, COLR), drawings, JSON, threads
#   glyphscan::tools   compare, inspect, lint, the HTML reports, the curve toolkit
#   glyphscan::text    text layout and rendering: HarfBuzz, FriBiDi, ICU, fontconfig (when found)
# glyphscan::glyphscan is all but text. Static by default; -DBUILD_SHARED_LIBS=ON builds them shared.
find_package(Threads REQUIRED)
function(glyphscan_library name)
  add_library(glyphscan_${name} ${ARGN})
  add_library(glyphscan::${name} ALIAS glyphscan_${name})
  target_include_directories(glyphscan_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(glyphscan_${name} PUBLIC cxx_std_20)  # the headers are C++20: a C++17 host compiles what links them as C++20
  # Shared, each installed library finds the ones it links beside itself ($ORIGIN): a program's own run path
  # reaches only the libraries it links directly.
  set_target_properties(glyphscan_${name} PROPERTIES EXPORT_NAME ${name} VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
    INSTALL_RPATH "$ORIGIN")
endfunction()

glyphscan_library(raster
  src/raster/names.cpp
  src/raster/utf8.cpp
  src/raster/geometry.cpp
  src/raster/bezier.cpp
  src/raster/outline.cpp
  src/raster/flatten.cpp
  src/raster/overlap.cpp
  src/raster/intersect.cpp
  src/raster/distance.cpp
  src/raster/raster.cpp
  src/raster/accumulate.cpp
  src/raster/sweep.cpp
  src/raster/resolve.cpp
  src/raster/image.cpp)
# The resolve's AVX2 steps (src/raster/raster_avx2.cpp), chosen at run time where the CPU has AVX2; that file
# alone is compiled for AVX2. x86-64 only; elsewhere the baseline path is all there is.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_sources(glyphscan_raster PRIVATE src/raster/raster_avx2.cpp)
  set_source_files_properties(src/raster/raster_avx2.cpp PROPERTIES COMPILE_OPTIONS -mavx2)
  target_compile_definitions(glyphscan_raster PRIVATE GLYPHSCAN_HAVE_AVX2)
endif()

glyphscan_library(font
  src/font/font.cpp
  src/font/flatten_outline.cpp
  src/font/glyph.cpp
  src/font/freetype_render.cpp
  src/font/default_font.cpp
  src/font/file_io.cpp
  src/font/png.cpp
  src/font/json.cpp
  src/font/parallel.cpp
  src/font/draw.cpp
  src/font/color.cpp
  src/font/colr.cpp
  src/font/paint.cpp
  src/font/lcd.cpp)
# FreeType is public: the bridge header includes FreeType's.
target_link_libraries(glyphscan_font PUBLIC glyphscan_raster Freetype::Freetype Threads::Threads PRIVATE PNG::PNG ZLIB::ZLIB)

glyphscan_library(tools
  src/tools/compare.cpp
  src/tools/compare_sdf.cpp
  src/tools/compare_lcd.cpp
  src/tools/report_html.cpp
  src/tools/inspect.cpp
  src/tools/lint.cpp
  src/tools/spline.cpp)
target_link_libraries(glyphscan_tools PUBLIC glyphscan_font PRIVATE ZLIB::ZLIB)

add_library(glyphscan INTERFACE)
add_library(glyphscan::glyphscan ALIAS glyphscan)
target_link_libraries(glyphscan INTERFACE glyphscan_tools)

if(GLYPHSCAN_TEXT)
  glyphscan_library(text
    src/text/bidi.cpp
    src/text/breaking.cpp
    src/text/composite.cpp
    src/text/font_info.cpp
    src/text/sfnt_tables.cpp
    src/text/fonts.cpp
    src/text/layout.cpp
    src/text/shaping.cpp
    src/text/svg.cpp
    src/text/atlas.cpp
    src/text/whole_text.cpp
    src/text/font_diff.cpp
    src/text/font_diff_report.cpp
    src/text/word_lists.cpp
    src/text/corpus.cpp)
  target_link_libraries(glyphscan_text PUBLIC glyphscan_tools PRIVATE PkgConfig::TEXT_DEPS)  # tools: diff and many fonts' records
endif()
# The default font is embedded with the assembler's .incbin: no generated source, no build-time tool.
set(GLYPHSCAN_DEFAULT_FONT ${CMAKE_CURRENT_SOURCE_DIR}/fonts/DejaVuSans.ttf)
set_source_files_properties(src/font/default_font.cpp PROPERTIES
  COMPILE_DEFINITIONS "GLYPHSCAN_DEFAULT_FONT_PATH=\"${GLYPHSCAN_DEFAULT_FONT}\""
  OBJECT_DEPENDS ${GLYPHSCAN_DEFAULT_FONT})
# The report pages' sources, embedded the same way.
set(GLYPHSCAN_REPORT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src/tools/report)
set(GLYPHSCAN_REPORT_SOURCES)
foreach(file page.html report.css report.js compare.html compare.css compare.js lint.html lint.css lint.js
    diff.html diff.css diff.js index.html index.css index.js)
  list(APPEND GLYPHSCAN_REPORT_SOURCES ${GLYPHSCAN_REPORT_DIR}/${file})
endforeach()
set_source_files_properties(src/tools/report_html.cpp PROPERTIES
  COMPILE_DEFINITIONS "GLYPHSCAN_REPORT_DIR=\"${GLYPHSCAN_REPORT_DIR}\""
  OBJECT_DEPENDS "${GLYPHSCAN_REPORT_SOURCES}")

if(GLYPHSCAN_TEXT)
# ---- the command-line tool ---------------------------------------------------
add_executable(glyphscan_cli
  src/cli/main.cpp
  src/cli/args.cpp
  src/cli/cmd_glyph.cpp
  src/cli/cmd_atlas.cpp
  src/cli/cmd_bench.cpp
  src/cli/cmd_compare.cpp
  src/cli/cmd_curve.cpp
  src/cli/cmd_diff.cpp
  src/cli/corpus_run.cpp
  src/cli/cmd_inspect.cpp
  src/cli/cmd_info.cpp
  src/cli/cmd_lint.cpp
  src/cli/cmd_render.cpp
  src/cli/progress.cpp
  src/cli/bench_plain.cpp)
set_target_properties(glyphscan_cli PROPERTIES OUTPUT_NAME glyphscan)
if(BUILD_SHARED_LIBS)  # the installed command finds the installed libraries
  set_target_properties(glyphscan_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()
target_include_directories(glyphscan_cli PRIVATE src/cli src)  # src/: the library's private switches (raster/resolve.hpp: bench --simd)
find_package(Threads REQUIRED)
target_link_libraries(glyphscan_cli PRIVATE glyphscan_text glyphscan_tools)
target_compile_definitions(glyphscan_cli PRIVATE GLYPHSCAN_VERSION="${PROJECT_VERSION}"
  # Where --font finds the bundled fonts by name: installed, then in this source tree (for the build tree).
  GLYPHSCAN_FONT_DIRS="${CMAKE_INSTALL_FULL_DATADIR}/glyphscan/fonts:${PROJECT_SOURCE_DIR}/fonts")

# ---- glyphscan-bench: bench with the peers and the allocation counter; never installed -----------------
# The installed glyphscan links no other rasterizer and keeps the runtime's operator new (its bench has
# src/cli/bench_plain.cpp in their place); this one, for the tests and for measuring, has bench/.
add_executable(glyphscan_bench bench/main.cpp bench/peers.cpp bench/alloc_count.cpp src/cli/cmd_bench.cpp src/cli/args.cpp
  src/cli/progress.cpp)
set_target_properties(glyphscan_bench PROPERTIES OUTPUT_NAME glyphscan-bench)
target_include_directories(glyphscan_bench PRIVATE src/cli src)
target_link_libraries(glyphscan_bench PRIVATE glyphscan_text glyphscan_tools)
target_compile_definitions(glyphscan_bench PRIVATE GLYPHSCAN_FONT_DIRS="${CMAKE_INSTALL_FULL_DATADIR}/glyphscan/fonts:${PROJECT_SOURCE_DIR}/fonts")

# The peers of `bench --peers` (bench/peers.cpp), each built in when found; the set-up installs them all.
# ab_glyph_rasterizer is Rust: a static library of bench/ab_glyph built by cargo, offline, from Debian's
# crate registry (librust-ab-glyph-rasterizer-dev), Debian's own cargo first. Not in sanitizer or fuzzer
# builds: they are other projects' code, which those builds do not test.
option(GLYPHSCAN_PEERS "Build the other rasterizers into bench --peers when they are found" ${PROJECT_IS_TOP_LEVEL})
set(peer_agg 0)
set(peer_cairo 0)
set(peer_stb 0)
set(peer_ab_glyph 0)
if(GLYPHSCAN_PEERS AND NOT GLYPHSCAN_SANITIZE AND NOT GLYPHSCAN_TSAN AND NOT GLYPHSCAN_FUZZ)
  pkg_check_modules(PEER_AGG QUIET IMPORTED_TARGET libagg)
  pkg_check_modules(PEER_CAIRO QUIET IMPORTED_TARGET cairo)
  pkg_check_modules(PEER_STB QUIET IMPORTED_TARGET stb)
  foreach(peer AGG CAIRO STB)
    if(PEER_${peer}_FOUND)
      string(TOLOWER ${peer} name)
      set(peer_${name} 1)
      target_link_libraries(glyphscan_bench PRIVATE PkgConfig::PEER_${peer})
    endif()
  endforeach()
  find_program(GLYPHSCAN_CARGO cargo PATHS /usr/bin NO_DEFAULT_PATH)
  find_program(GLYPHSCAN_CARGO cargo)
  set(ab_glyph_registry /usr/share/cargo/registry)
  if(GLYPHSCAN_CARGO AND EXISTS ${ab_glyph_registry}/ab_glyph_rasterizer-0.1.7)
    set(peer_ab_glyph 1)
    set(ab_glyph_dir ${CMAKE_CURRENT_BINARY_DIR}/ab_glyph)
    file(WRITE ${ab_glyph_dir}/cargo-home/config.toml
      "[source.crates-io]\nreplace-with = \"debian\"\n[source.debian]\ndirectory = \"${ab_glyph_registry}\"\n")
    set(ab_glyph_lib ${ab_glyph_dir}/release/libglyphscan_ab_glyph.a)
    add_custom_command(OUTPUT ${ab_glyph_lib}
      COMMAND ${CMAKE_COMMAND} -E env CARGO_HOME=${ab_glyph_dir}/cargo-home ${GLYPHSCAN_CARGO} build --offline --locked
              --release --quiet --manifest-path ${CMAKE_CURRENT_SOURCE_DIR}/bench/ab_glyph/Cargo.toml --target-dir ${ab_glyph_dir}
      DEPENDS bench/ab_glyph/lib.rs bench/ab_glyph/Cargo.toml bench/ab_glyph/Cargo.lock
      COMMENT "cargo: ab_glyph_rasterizer for bench --peers")
    add_custom_target(glyphscan_ab_glyph DEPENDS ${ab_glyph_lib})
    add_dependencies(glyphscan_bench glyphscan_ab_glyph)
    target_link_libraries(glyphscan_bench PRIVATE ${ab_glyph_lib} ${CMAKE_DL_LIBS} m)
  endif()
endif()
target_compile_definitions(glyphscan_bench PRIVATE GLYPHSCAN_PEER_AGG=${peer_agg} GLYPHSCAN_PEER_CAIRO=${peer_cairo}
  GLYPHSCAN_PEER_STB=${peer_stb} GLYPHSCAN_PEER_AB_GLYPH=${peer_ab_glyph})
math(EXPR GLYPHSCAN_PEERS_BUILT "${peer_agg} + ${peer_cairo} + ${peer_stb} + ${peer_ab_glyph}")  # for the tests

# ---- the Python module ------------------------------------------------------------
# import glyphscan: built when Python 3's development files, NumPy and pybind11 are found (Debian's
# python3-dev, python3-numpy, pybind11-dev), for Debian's interpreter unless -DPython3_EXECUTABLE names
# another: this machine's first python3 on PATH may lack NumPy. Not in sanitizer or fuzzer builds (the
# interpreter is not instrumented). The package is assembled in build/python/glyphscan (PYTHONPATH=build/python).
option(GLYPHSCAN_PYTHON "Build the Python module when its dependencies are found" ${PROJECT_IS_TOP_LEVEL})
if(GLYPHSCAN_PYTHON AND NOT GLYPHSCAN_SANITIZE AND NOT GLYPHSCAN_TSAN AND NOT GLYPHSCAN_FUZZ)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
  find_package(pybind11 CONFIG QUIET)
  if(Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND)
    pybind11_add_module(glyphscan_python src/python/module.cpp)
    set(GLYPHSCAN_PYTHON_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/python/glyphscan)
    set_target_properties(glyphscan_python PROPERTIES OUTPUT_NAME _glyphscan LIBRARY_OUTPUT_DIRECTORY ${GLYPHSCAN_PYTHON_PACKAGE})
    target_link_libraries(glyphscan_python PRIVATE glyphscan_text glyphscan_tools)
    set(GLYPHSCAN_PYTHON_FILES __init__.py __init__.pyi corpus.py curves.py curves.pyi py.typed)
    foreach(file ${GLYPHSCAN_PYTHON_FILES})
      configure_file(src/python/glyphscan/${file} ${GLYPHSCAN_PYTHON_PACKAGE}/${file} COPYONLY)
    endforeach()
    set(GLYPHSCAN_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages" CACHE STRING
        "where cmake --install puts the Python package, under the prefix (Debian's site directory for /usr/local)")
    if(GLYPHSCAN_INSTALL)
      install(TARGETS glyphscan_python LIBRARY DESTINATION ${GLYPHSCAN_PYTHON_INSTALL_DIR}/glyphscan)
      list(TRANSFORM GLYPHSCAN_PYTHON_FILES PREPEND src/python/glyphscan/ OUTPUT_VARIABLE python_sources)
      install(FILES ${python_sources} DESTINATION ${GLYPHSCAN_PYTHON_INSTALL_DIR}/glyphscan)
    endif()
    message(STATUS "glyphscan: the Python module, for ${Python3_EXECUTABLE}")
  else()
    message(STATUS "glyphscan: no Python module (needs python3-dev, python3-numpy and pybind11-dev)")
  endif()
endif()
endif()  # GLYPHSCAN_TEXT

if(GLYPHSCAN_INSTALL)
# ---- man pages -------------------------------------------------------------------
# glyphscan(1) and glyphscan-COMMAND(1), made from the README and docs/COMMAND.md by docs/man.py (the
# manual's pages are their source: each fact is written once); with Debian's python3, else none.
find_program(GLYPHSCAN_DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(GLYPHSCAN_TEXT AND GLYPHSCAN_DEBIAN_PYTHON)
  set(GLYPHSCAN_MAN_PAGES glyphscan glyphscan-render glyphscan-glyph glyphscan-compare glyphscan-info glyphscan-inspect
      glyphscan-lint glyphscan-curve glyphscan-bench glyphscan-atlas)
  set(man_outputs)
  foreach(page ${GLYPHSCAN_MAN_PAGES})
    list(APPEND man_outputs ${CMAKE_CURRENT_BINARY_DIR}/man/${page}.1)
  endforeach()
  file(GLOB man_sources ${CMAKE_CURRENT_SOURCE_DIR}/docs/*.md)
  add_custom_command(OUTPUT ${man_outputs}
    COMMAND ${GLYPHSCAN_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/man.py ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/man ${PROJECT_VERSION}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/docs/man.py ${CMAKE_CURRENT_SOURCE_DIR}/README.md ${man_sources}
    COMMENT "man pages from the README and docs/")
  add_custom_target(glyphscan_man ALL DEPENDS ${man_outputs})
  if(GLYPHSCAN_INSTALL)
    install(FILES ${man_outputs} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  endif()
endif()

# ---- install and package config ----------------------------------------------
# find_package(glyphscan) gives glyphscan::raster, ::font, ::tools and ::glyphscan (all three);
# find_package(glyphscan COMPONENTS text) also glyphscan::text. pkg-config: glyphscan-raster,
# glyphscan-font, glyphscan-tools, glyphscan (all three) and glyphscan-text.
install(TARGETS glyphscan glyphscan_raster glyphscan_font glyphscan_tools EXPORT glyphscanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
if(GLYPHSCAN_TEXT)
  install(TARGETS glyphscan_text EXPORT glyphscanTextTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(TARGETS glyphscan_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT glyphscanTextTargets NAMESPACE glyphscan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/glyphscan)
endif()
install(DIRECTORY fonts/ DESTINATION ${CMAKE_INSTALL_DATADIR}/glyphscan/fonts)  # the bundled fonts and their licences
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/glyphscan)
install(DIRECTORY include/glyphscan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT glyphscanTargets NAMESPACE glyphscan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/glyphscan)
include(CMakePackageConfigHelpers)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/glyphscanConfig.cmake.in [=[
@PACKAGE_INIT@
include(CMakeFindDependencyMacro)
find_dependency(Freetype)
find_dependency(PNG)
find_dependency(ZLIB)
find_dependency(Threads)
include("${CMAKE_CURRENT_LIST_DIR}/glyphscanTargets.cmake")
set(glyphscan_glyphscan_FOUND TRUE)
if("text" IN_LIST glyphscan_FIND_COMPONENTS)
  find_dependency(PkgConfig)
  pkg_check_modules(TEXT_DEPS IMPORTED_TARGET harfbuzz fribidi icu-uc fontconfig)
  if(TEXT_DEPS_FOUND)
    include("${CMAKE_CURRENT_LIST_DIR}/glyphscanTextTargets.cmake")
    set(glyphscan_text_FOUND TRUE)
  endif()
endif()
check_required_components(glyphscan)
]=])
configure_package_config_file(${CMAKE_CURRENT_BINARY_DIR}/glyphscanConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/glyphscanConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/glyphscan)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/glyphscanConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/glyphscanConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/glyphscanConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/glyphscan)
# pkg-config files, relative to where they are installed (so that cmake --install --prefix P works). The
# libraries are static by default: then what they link is a plain requirement, so that plain
# `pkg-config --libs glyphscan` (no --static) links; shared, it is private.
file(RELATIVE_PATH pc_to_prefix /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
# Each: description; requires (other .pc files); private requires (what the library links privately); the
# library, none for the umbrella.
set(pc_raster "glyphscan's rasterizer: Bezier outlines, flattening, exact-area filler" "" "" glyphscan_raster)
set(pc_font "glyphscan's fonts through FreeType, glyphs to pixels, PNG, colour glyphs" "glyphscan-raster freetype2" "libpng zlib" glyphscan_font)
set(pc_tools "glyphscan's tools: compare against FreeType, inspect, lint, HTML reports, curves" "glyphscan-font" "zlib" glyphscan_tools)
set(pc_glyphscan "exact-area glyph rasterizer over FreeType outlines (raster, font and tools)" "glyphscan-tools" "" "")
set(pc_text "glyphscan's text layout and rendering (HarfBuzz, FriBiDi, ICU, fontconfig), font diffs, many fonts" "glyphscan-tools" "harfbuzz fribidi icu-uc fontconfig" glyphscan_text)
foreach(part raster font tools glyphscan text)
  if(part STREQUAL "text" AND NOT GLYPHSCAN_TEXT)
    continue()
  endif()
  list(GET pc_${part} 0 pc_description)
  list(GET pc_${part} 1 pc_requires)
  list(GET pc_${part} 2 pc_requires_private)
  list(GET pc_${part} 3 pc_lib)
  if(part STREQUAL "glyphscan")
    set(pc glyphscan)
    set(pc_libs "")
  else()
    set(pc glyphscan-${part})
    set(pc_libs "Libs: -L\${libdir} -l${pc_lib}\nLibs.private: -lpthread\n")
  endif()
  if(NOT BUILD_SHARED_LIBS)
    string(APPEND pc_requires " ${pc_requires_private}")
    set(pc_requires_private "")
  endif()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${pc}.pc "prefix=\${pcfiledir}/${pc_to_prefix}
libdir=\${prefix}/${CMAKE_INSTALL_LIBDIR}
includedir=\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}

Name: ${pc}
Description: ${pc_description}
Version: ${PROJECT_VERSION}
Requires: ${pc_requires}
Requires.private: ${pc_requires_private}
${pc_libs}Cflags: -I\${includedir}
")
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()
endif()  # GLYPHSCAN_INSTALL

# ---- tests ---------------------------------------------------------------------
if(GLYPHSCAN_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GLYPHSCAN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
