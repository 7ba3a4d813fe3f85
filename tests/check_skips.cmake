# ctest's skip regular expression counts only deliberate skips: run tests/support/
# skip_probe.cpp and apply SKIP_REGEX to its output as ctest would.
#   -DPROBE=<skip_probe executable> -DSKIP_REGEX=<the expression tests/CMakeLists.txt sets>
execute_process(COMMAND ${PROBE} --gtest_filter=FailedSetUpSuite.*
                RESULT_VARIABLE failed_code OUTPUT_VARIABLE failed_out ERROR_VARIABLE failed_out)
if(failed_code EQUAL 0)
  message(FATAL_ERROR "a failed SetUpTestSuite exited 0:\n${failed_out}")
endif()
if(failed_out MATCHES "${SKIP_REGEX}")
  message(FATAL_ERROR "ctest would count a failed SetUpTestSuite as a skip "
                      "(SKIP_REGULAR_EXPRESSION '${SKIP_REGEX}' matches):\n${failed_out}")
endif()
execute_process(COMMAND ${PROBE} --gtest_filter=DeliberateSkip.*
                RESULT_VARIABLE skip_code OUTPUT_VARIABLE skip_out ERROR_VARIABLE skip_out)
if(NOT skip_out MATCHES "${SKIP_REGEX}")
  message(FATAL_ERROR "ctest would not count a deliberate skip as a skip "
                      "(SKIP_REGULAR_EXPRESSION '${SKIP_REGEX}'):\n${skip_out}")
endif()
