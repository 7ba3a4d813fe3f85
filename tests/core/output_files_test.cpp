// ctest-labels: unit
#include "src/core/output_files.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

namespace shipmotion {
namespace {

std::string tempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("shipmotion_output_test_" + name);
  std::filesystem::remove_all(dir);
  return dir.string();
}

TEST(OutputFiles, AtomicWriteLeavesNoTemporaryAndCreatesDirectories) {
  const std::string dir = tempDir("atomic");
  const std::string path = dir + "/a/b/file.txt";
  writeFileAtomic(path, "one");
  writeFileAtomic(path, "two");
  EXPECT_EQ(readFile(path), "two");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  EXPECT_THROW(readFile(dir + "/missing"), std::runtime_error);
}

TEST(OutputFiles, NumbersAreFormattedStably) {
  EXPECT_EQ(formatNumber(0.1), "0.1");
  EXPECT_EQ(formatNumber(-0.0), "0");
  EXPECT_EQ(formatNumber(1.0 / 3.0), "0.3333333333");
  EXPECT_EQ(formatNumber(1.025e7), "10250000");
  EXPECT_EQ(formatNumber(6.4e19), "6.4e+19");
  EXPECT_EQ(formatNumber(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(formatNumber(-HUGE_VAL), "-inf");
  EXPECT_EQ(formatJsonNumber(0.1), "0.1");
  EXPECT_EQ(formatJsonNumber(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(formatJsonNumber(3.0), "3");
  EXPECT_EQ(formatJsonNumber(HUGE_VAL), "null");
}

TEST(OutputFiles, CsvBytesAndParse) {
  CsvTable table({"time_s", "roll_deg"});
  table.addRow({0.0, 1.5});
  table.addRow({0.1, -2.0 / 3.0});
  const std::string text = table.toString();
  EXPECT_EQ(text, "time_s,roll_deg\n0,1.5\n0.1,-0.6666666667\n");
  const CsvTable back = CsvTable::parse(text, "t.csv");
  EXPECT_EQ(back.getColumns(), table.getColumns());
  EXPECT_EQ(back.toString(), text);
  EXPECT_THROW(CsvTable::parse("a,b\n1\n", "bad.csv"), std::runtime_error);
}

TEST(OutputFiles, JsonIsDeterministicWithKeyOrderKept) {
  JsonValue value = JsonValue::object();
  value.set("z", 1).set("a", "text \"quoted\"\n").set("list", JsonValue::numbers({1.5, 2}));
  JsonValue nested = JsonValue::object();
  nested.set("ok", true).set("none", JsonValue());
  value.set("nested", nested).set("z", 2);
  EXPECT_EQ(value.dump(),
            "{\n  \"z\": 2,\n  \"a\": \"text \\\"quoted\\\"\\n\",\n  \"list\": [1.5, 2],\n"
            "  \"nested\": {\n    \"ok\": true,\n    \"none\": null\n  }\n}\n");
  EXPECT_EQ(nested.dumpCompact(), "{\"ok\": true, \"none\": null}");
}

TEST(OutputFiles, SummaryMarksCompletionFirst) {
  const std::string path = tempDir("summary") + "/summary.json";
  JsonValue summary = JsonValue::object();
  summary.set("name", "x");
  writeSummary(path, summary, false);
  EXPECT_EQ(readFile(path), "{\n  \"complete\": false,\n  \"name\": \"x\"\n}\n");
  writeSummary(path, summary, true);
  EXPECT_EQ(readFile(path), "{\n  \"complete\": true,\n  \"name\": \"x\"\n}\n");
}

}  // namespace
}  // namespace shipmotion
