// A deliberate skip: GTEST_SKIP with the marker that ctest's SKIP_REGULAR_EXPRESSION matches
// (tests/CMakeLists.txt). gtest also prints "[  SKIPPED ]" for tests it did not run because
// a fixture's SetUpTestSuite failed; ctest must count those as failures, so it matches only
// this marker, never gtest's own SKIPPED line. Use it only for a condition outside the
// project (e.g. reference data absent from the machine), never for one that is an error.
#pragma once

#include <gtest/gtest.h>

// e.g. SHIPMOTION_SKIP() << "../shared/reference/hulls is absent";
#define SHIPMOTION_SKIP() GTEST_SKIP() << "shipmotion-deliberate-skip: "
