// ctest-labels: unit
// The project's JSON writer (JsonValue, src/core/output_files.h) read back by an
// independent parser, nlohmann-json (Debian nlohmann-json3-dev): every number reads back
// as the same double, keys keep their order (ordered_json), strings their bytes, in both
// the pretty and the compact form. nlohmann-json is not the writer itself: its serializer
// writes integral doubles as "2.0" and has no hook for the number format, while
// summary.json and hydrostatics.json promise the shortest text that reads back exactly
// and integers without a fraction (formatJsonNumber).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "src/core/output_files.h"

namespace shipmotion {
namespace {

using nlohmann::ordered_json;

TEST(JsonWriterNlohmann, NumbersReadBackAsTheSameDouble) {
  std::mt19937_64 random(20261220);  // fixed seed
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                -2.0,
                                0.1,
                                1.0 / 3.0,
                                1e-300,
                                5e-324,
                                1.7976931348623157e308,
                                123456789012345678.0,
                                1e15,
                                1e15 + 1};
  for (int i = 0; i < 20000; ++i) {
    uint64_t bits = random();
    double x;
    std::memcpy(&x, &bits, sizeof x);
    if (std::isfinite(x)) values.push_back(x);
  }
  const JsonValue array = JsonValue::numbers(values);
  for (const std::string& text : {array.dump(), array.dumpCompact()}) {
    const ordered_json parsed = ordered_json::parse(text);
    ASSERT_EQ(parsed.size(), values.size());
    for (size_t i = 0; i < values.size(); ++i)
      ASSERT_EQ(parsed[i].get<double>(), values[i]) << formatJsonNumber(values[i]);
  }
}

TEST(JsonWriterNlohmann, KeysKeepTheirOrderAndStringsTheirBytes) {
  const std::string odd = "quote \" backslash \\ tab \t newline \n bell \x07 utf-8 \xc3\xa9";
  JsonValue nested = JsonValue::object();
  nested.set("z", 1).set("a", odd).set("m", JsonValue()).set("b", false);
  JsonValue list = JsonValue::array();
  list.push(nested).push(JsonValue::numbers({1.5, 2.0})).push("x");
  JsonValue root = JsonValue::object();
  root.set("zeta", 3)
      .set("alpha", list)
      .set("nan", std::nan(""))
      .set("raw", JsonValue::raw(nested.dumpCompact()));
  for (const std::string& text : {root.dump(), root.dumpCompact()}) {
    const ordered_json parsed = ordered_json::parse(text);
    std::vector<std::string> keys;
    for (const auto& item : parsed.items()) keys.push_back(item.key());
    EXPECT_EQ(keys, (std::vector<std::string>{"zeta", "alpha", "nan", "raw"}));
    const ordered_json& first = parsed["alpha"][0];
    std::vector<std::string> inner;
    for (const auto& item : first.items()) inner.push_back(item.key());
    EXPECT_EQ(inner, (std::vector<std::string>{"z", "a", "m", "b"}));
    EXPECT_EQ(first["a"].get<std::string>(), odd);
    EXPECT_TRUE(first["m"].is_null());
    EXPECT_TRUE(parsed["nan"].is_null());  // non-finite numbers are written as null
    EXPECT_EQ(parsed["raw"], first);
    EXPECT_EQ(parsed["alpha"][1][1].get<double>(), 2.0);
  }
}

}  // namespace
}  // namespace shipmotion
