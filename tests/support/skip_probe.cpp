// A gtest program for tests/check_skips.cmake: one suite whose SetUpTestSuite fails (gtest
// then prints SKIPPED for its test and exits 1) and one deliberate skip. Not a ctest test
// itself: the check runs it and applies ctest's skip regular expression to its output.
#include <gtest/gtest.h>

#include "tests/support/deliberate_skip.h"

namespace {

class FailedSetUpSuite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { FAIL() << "set-up of the suite failed"; }
};

TEST_F(FailedSetUpSuite, NeverRuns) { SUCCEED(); }

TEST(DeliberateSkip, CarriesTheMarker) { SHIPMOTION_SKIP() << "nothing to check here"; }

}  // namespace
