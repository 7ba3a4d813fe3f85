include(GoogleTest)

# One executable per tests/<layer>/*_test.cpp (tests/ mirrors src/ and forces/). A test file states its ctest label in a line
#   // ctest-labels: analytic
# (one of unit, analytic, regression: gtest_discover_tests cannot carry a list of labels
# through to set_tests_properties). Tests run from the build directory.
# ctest counts a test as skipped only when its output carries the marker of a deliberate
# skip (SHIPMOTION_SKIP() in tests/support/deliberate_skip.h). gtest_discover_tests' default,
# gtest's "[  SKIPPED ]" line, also matched the tests that gtest did not run because a
# fixture's SetUpTestSuite failed, so such failures passed.
set(SHIPMOTION_SKIP_REGEX "shipmotion-deliberate-skip: ")
file(GLOB SHIPMOTION_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*_test.cpp)
foreach(test_source ${SHIPMOTION_TEST_SOURCES})
  get_filename_component(test_name ${test_source} NAME_WE)
  file(STRINGS ${test_source} label_line REGEX "^// ctest-labels:" LIMIT_COUNT 1)
  if(NOT label_line)
    message(FATAL_ERROR "${test_source} has no '// ctest-labels:' line")
  endif()
  string(REGEX REPLACE "^// ctest-labels:[ ]*" "" label "${label_line}")
  if(NOT label MATCHES "^(unit|analytic|regression)$")
    message(FATAL_ERROR "${test_source}: ctest label '${label}' is not one of unit, analytic, regression")
  endif()
  add_executable(${test_name} ${test_source})
  target_compile_options(${test_name} PRIVATE ${SHIPMOTION_WARNINGS})
  target_link_libraries(${test_name} PRIVATE shipmotion GTest::gtest GTest::gtest_main)
  target_compile_definitions(${test_name} PRIVATE
      SHIPMOTION_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  # SHIPMOTION_PCH: the first test precompiles the headers, the others reuse them
  if(SHIPMOTION_PCH)
    if(NOT SHIPMOTION_TEST_PCH_TARGET)
      set(SHIPMOTION_TEST_PCH_TARGET ${test_name})
      target_precompile_headers(${test_name} PRIVATE <gtest/gtest.h> ${SHIPMOTION_PCH_HEADERS})
    else()
      target_precompile_headers(${test_name} REUSE_FROM ${SHIPMOTION_TEST_PCH_TARGET})
    endif()
  endif()
  gtest_discover_tests(${test_name}
      WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
      PROPERTIES LABELS "${label}" SKIP_REGULAR_EXPRESSION "${SHIPMOTION_SKIP_REGEX}"
      DISCOVERY_TIMEOUT 60)
endforeach()

# the reader's test writes its netCDF files with the library itself (the program loads it
# only when it reads one, CMakeLists.txt)
target_link_libraries(capytaine_reader_test PRIVATE PkgConfig::NETCDF)
# ... and the command itself does not link it (nor anything that pulls it in)
add_test(NAME Build.CommandLoadsNetcdfOnlyWhenItReadsAFile
         COMMAND sh -c "ldd \"$1\" | grep -q libSimTKsimbody && ! ldd \"$1\" | grep -q libnetcdf" sh
                 $<TARGET_FILE:shipmotion_cli>)
set_tests_properties(Build.CommandLoadsNetcdfOnlyWhenItReadsAFile PROPERTIES LABELS unit)

# a missing ./paper_figures is a build error: build it with its test
if(TARGET paper_figures_test AND TARGET paper_figures)
  add_dependencies(paper_figures_test paper_figures)
endif()

# The skip regular expression above matches deliberate skips only.
add_executable(skip_probe support/skip_probe.cpp)
target_link_libraries(skip_probe PRIVATE GTest::gtest GTest::gtest_main)
target_include_directories(skip_probe PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME Ctest.SkipsAreOnlyDeliberate
         COMMAND ${CMAKE_COMMAND} -DPROBE=$<TARGET_FILE:skip_probe>
                 "-DSKIP_REGEX=${SHIPMOTION_SKIP_REGEX}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_skips.cmake)
set_tests_properties(Ctest.SkipsAreOnlyDeliberate PROPERTIES LABELS unit)

# No include points up the layers (cmake/layers.cmake).
add_test(NAME Layering.NoIncludePointsUp
         COMMAND ${CMAKE_COMMAND} -DSHIPMOTION_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(Layering.NoIncludePointsUp PROPERTIES LABELS unit)

# The browser test: the demo's report.html and replay.html in headless Chromium
# (tests/browser/check_pages.py; skipped deliberately when chromium is not installed).
# 10 plots: roll, heave and pitch with their early-time plots, GZ, drafts, GM, mass. Then
# the replay of scenarios/crane_lift.yaml: the crane, the wire, the hanging load, the sea.
add_test(NAME Browser.ReportAndReplayDrawWithoutErrors
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser/check_pages.py
                 $<TARGET_FILE:shipmotion_cli> ${CMAKE_BINARY_DIR}/browser 10
                 ${PROJECT_SOURCE_DIR}/scenarios/crane_lift.yaml)
set_tests_properties(Browser.ReportAndReplayDrawWithoutErrors PROPERTIES
                     LABELS browser SKIP_REGULAR_EXPRESSION "${SHIPMOTION_SKIP_REGEX}"
                     TIMEOUT 600)
