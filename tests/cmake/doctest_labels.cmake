# Registers every doctest case of the unit-test binary as its own ctest test, labelled "fast" and by its
# stage (the file's TEST_SUITE, "fast-<stage>": ctest -L fast-raster) or "threads" (the cases that run work
# on several threads, for the ThreadSanitizer run). Included by ctest (TEST_INCLUDE_FILES), so the list
# is read from the binary itself each run: a new, renamed or moved case is never left out. The names come
# from doctest's XML listing, so that any character in them (commas, semicolons) survives.
# Needs TESTS_EXE and TESTS_DIR (set by tests/CMakeLists.txt in the included file's header).
execute_process(COMMAND "${TESTS_EXE}" --list-test-cases --reporters=xml OUTPUT_VARIABLE xml RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  add_test(unit-test-listing "${TESTS_EXE}" --list-test-cases)  # fails, and says why
  return()
endif()
string(REPLACE ";" "<semicolon>" xml "${xml}")  # list separators in CMake: kept out until each name is whole
string(REGEX MATCHALL "<TestCase name=\"[^\"]*\" testsuite=\"[^\"]*\"" cases "${xml}")
foreach(entry IN LISTS cases)
  string(REGEX REPLACE "^<TestCase name=\"([^\"]*)\" testsuite=\"([^\"]*)\"$" "\\1" name "${entry}")
  string(REGEX REPLACE "^<TestCase name=\"([^\"]*)\" testsuite=\"([^\"]*)\"$" "\\2" suite "${entry}")
  # XML's escapes, &amp; last.
  string(REPLACE "&quot;" "\"" name "${name}")
  string(REPLACE "&apos;" "'" name "${name}")
  string(REPLACE "&lt;" "<" name "${name}")
  string(REPLACE "&gt;" ">" name "${name}")
  string(REPLACE "&amp;" "&" name "${name}")
  string(REPLACE "<semicolon>" ";" name "${name}")
  # doctest's filter: a comma separates filters and * ? are wildcards; the backslash escapes the comma.
  string(REPLACE "," "\\," filter "${name}")
  string(REPLACE "fast-" "" stage "${suite}")
  add_test("${name}" "${TESTS_EXE}" "--test-case=${filter}")
  set_tests_properties("${name}" PROPERTIES WORKING_DIRECTORY "${TESTS_DIR}" LABELS "fast;${suite};${stage}")
endforeach()
