// ctest-labels: unit
// The result files' JSON (src/core/json.h): nlohmann-json's ordered_json written by
// dumpJson. Expected bytes are written out by hand from the format the header promises
// (two-space indent, keys in insertion order, shortest round-trip numbers, null for
// non-finite); numbers are read back with strtod, a parser independent of nlohmann's.
#include "src/core/json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "src/core/output_files.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

TEST(Json, KeysKeepInsertionOrderAndTheBytesAreFixed) {
  Json value = Json::object();
  value["z"] = 1;
  value["a"] = "text \"quoted\"\n";
  value["list"] = Json::array({1.5, 2.0});
  value["count"] = 3;
  Json nested = Json::object();
  nested["ok"] = true;
  nested["none"] = Json();
  value["nested"] = nested;
  value["empty"] = Json::array();
  value["nothing"] = Json::object();
  value["z"] = 2;  // replaced in place, not moved to the end
  EXPECT_EQ(dumpJson(value),
            "{\n"
            "  \"z\": 2,\n"
            "  \"a\": \"text \\\"quoted\\\"\\n\",\n"
            "  \"list\": [\n"
            "    1.5,\n"
            "    2.0\n"
            "  ],\n"
            "  \"count\": 3,\n"
            "  \"nested\": {\n"
            "    \"ok\": true,\n"
            "    \"none\": null\n"
            "  },\n"
            "  \"empty\": [],\n"
            "  \"nothing\": {}\n"
            "}\n");
  EXPECT_EQ(dumpJsonLine(nested), "{\"ok\":true,\"none\":null}");
  EXPECT_EQ(dumpJson(value), dumpJson(Json(value)));  // a copy writes the same bytes
}

TEST(Json, NonFiniteNumbersAreNull) {
  const double inf = std::numeric_limits<double>::infinity();
  const Json values = Json::array({std::nan(""), inf, -inf, -0.0, 0.1});
  EXPECT_EQ(dumpJsonLine(values), "[null,null,null,-0.0,0.1]");
}

TEST(Json, EveryFiniteDoubleReadsBackFromItsText) {
  // random bit patterns (every exponent, subnormals included), fixed seed; one item a line
  std::mt19937_64 bits(20261223);
  std::vector<double> values = {5e-324, std::numeric_limits<double>::max(), 1e15, 1e15 + 1,
                                0.1 + 0.2};
  while (values.size() < 50000) {
    const std::uint64_t b = bits();
    double value;
    std::memcpy(&value, &b, sizeof value);
    if (std::isfinite(value)) values.push_back(value);
  }
  std::istringstream text(dumpJson(Json(values)));
  std::string line;
  std::getline(text, line);
  ASSERT_EQ(line, "[");
  for (const double value : values) {
    ASSERT_TRUE(std::getline(text, line));
    const char* begin = line.c_str() + line.find_first_not_of(' ');
    char* end = nullptr;
    const double back = std::strtod(begin, &end);
    ASSERT_TRUE(*end == ',' || *end == '\0') << line;
    ASSERT_EQ(std::memcmp(&back, &value, sizeof value), 0) << line;
    // at most 17 significant digits (leading and trailing zeros aside): a round trip never
    // needs more
    std::string digits;
    for (const char* c = begin; c < end && *c != 'e'; ++c)
      if (*c >= '0' && *c <= '9') digits += *c;
    digits.erase(0, digits.find_first_not_of('0'));
    digits.erase(digits.find_last_not_of('0') + 1);
    ASSERT_LE(digits.size(), 17u) << line;
  }
}

TEST(Json, StringsKeepTheirUtf8BytesAndNeverThrow) {
  Json value = Json::object();
  value["s"] = "tab \t bell \x07 e-acute \xc3\xa9";
  value["bad"] = "cut \xc3";  // not UTF-8: U+FFFD instead of a throw
  EXPECT_EQ(dumpJsonLine(value),
            "{\"s\":\"tab \\t bell \\u0007 e-acute \xc3\xa9\",\"bad\":\"cut \xef\xbf\xbd\"}");
  EXPECT_EQ(dumpJson(value),
            "{\n  \"s\": \"tab \\t bell \\u0007 e-acute \xc3\xa9\",\n"
            "  \"bad\": \"cut \xef\xbf\xbd\"\n}\n");
}

TEST(Json, CompleteIsTheFirstKey) {
  Json summary = Json::object();
  summary["name"] = "x";
  summary["complete"] = true;  // a stale flag is replaced, not repeated
  summary["status"] = "ok";
  EXPECT_EQ(dumpJsonLine(markComplete(summary, false)),
            "{\"complete\":false,\"name\":\"x\",\"status\":\"ok\"}");
  EXPECT_EQ(dumpJsonLine(markComplete(Json::array({1}), true)),
            "{\"complete\":true,\"value\":[1]}");
}

TEST(Json, SummaryFileMarksCompletionFirst) {
  const std::filesystem::path dir = ::shipmotion::testing::testTempRoot() / "json_test";
  const std::string path = (dir / "summary.json").string();
  Json summary = Json::object();
  summary["name"] = "x";
  writeSummary(path, summary, false);
  EXPECT_EQ(readFile(path), "{\n  \"complete\": false,\n  \"name\": \"x\"\n}\n");
  writeSummary(path, summary, true);
  EXPECT_EQ(readFile(path), "{\n  \"complete\": true,\n  \"name\": \"x\"\n}\n");
  // written through an AtomicFile: no temporary is left beside it
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) files += entry.exists();
  EXPECT_EQ(files, 1);
}

}  // namespace
}  // namespace shipmotion
