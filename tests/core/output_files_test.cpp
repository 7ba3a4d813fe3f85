// ctest-labels: unit
#include "src/core/output_files.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

std::string tempDir(const std::string& name) {
  const auto dir = ::shipmotion::testing::testTempRoot() / ("shipmotion_output_test_" + name);
  std::filesystem::remove_all(dir);
  return dir.string();
}

// the names in dir, sorted
std::vector<std::string> listDir(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(OutputFiles, AtomicWriteLeavesNoTemporaryAndCreatesDirectories) {
  const std::string dir = tempDir("atomic");
  const std::string path = dir + "/a/b/file.txt";
  writeFileAtomic(path, "one");
  writeFileAtomic(path, "two");
  EXPECT_EQ(readFile(path), "two");
  EXPECT_EQ(listDir(dir + "/a/b"), std::vector<std::string>{"file.txt"});
  EXPECT_THROW(readFile(dir + "/missing"), std::runtime_error);
}

TEST(OutputFiles, TwoWritersOfOnePathNeverShareATemporary) {
  // two runs into one folder: each writer has its own temporary in the target folder, so
  // the file left is one writer's whole content, never a mix of both
  const std::string dir = tempDir("two_writers");
  const std::string path = dir + "/timeseries.csv";
  const std::string a(100000, 'a'), b(50000, 'b');
  {
    AtomicFile first(path), second(path);
    first.write(a.substr(0, 50000));
    second.write(b);
    first.write(a.substr(50000));
    const std::vector<std::string> names = listDir(dir);
    ASSERT_EQ(names.size(), 2u);  // two temporaries, neither under the final name
    EXPECT_NE(names[0], names[1]);
    for (const std::string& name : names) EXPECT_EQ(name.rfind(".timeseries.csv.", 0), 0u) << name;
    second.commit();
    EXPECT_EQ(readFile(path), b);
    first.commit();
  }
  EXPECT_EQ(readFile(path), a);
  EXPECT_EQ(listDir(dir), std::vector<std::string>{"timeseries.csv"});
}

TEST(OutputFiles, AnUncommittedFileLeavesThePathAsItWas) {
  const std::string dir = tempDir("uncommitted");
  const std::string path = dir + "/summary.json";
  writeFileAtomic(path, "old");
  {
    AtomicFile file(path);
    file.write("new, but never committed");
  }
  EXPECT_EQ(readFile(path), "old");
  EXPECT_EQ(listDir(dir), std::vector<std::string>{"summary.json"});
}

TEST(OutputFiles, AWriteThatHitsTheFileSizeLimitThrowsAndLeavesNoTemporary) {
  // a full disk without root: RLIMIT_FSIZE in a child process makes write(2) fail (EFBIG)
  // once the file would exceed 16 KiB, as ENOSPC would; the child reports by exit status
  const std::string dir = tempDir("file_size_limit");
  const std::string path = dir + "/timeseries.csv";
  writeFileAtomic(path, "old");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{16384, 16384};
    setrlimit(RLIMIT_FSIZE, &limit);
    int code = 0;
    try {
      writeFileAtomic(path, std::string(100000, 'x'));
      code = 10;  // no error: the test fails
    } catch (const std::runtime_error& error) {
      const std::string message = error.what();
      if (message.find("cannot write '" + path + "'") == std::string::npos) code = 11;
    }
    _exit(code);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "10: no error; 11: the message does not name the file";
  EXPECT_EQ(readFile(path), "old");
  EXPECT_EQ(listDir(dir), std::vector<std::string>{"timeseries.csv"});
}

TEST(OutputFiles, AFolderLockRefusesASecondHolderUntilReleased) {
  const std::string dir = tempDir("lock");
  const std::string lock_file = dir + "/" + OutputFolderLock::fileName();
  {
    const OutputFolderLock held(dir);  // creates the folder
    EXPECT_NE(readFile(lock_file).find("pid " + std::to_string(getpid())), std::string::npos);
    try {
      const OutputFolderLock second(dir);
      ADD_FAILURE() << "a second lock on a held folder was granted";
    } catch (const OutputFolderBusy& busy) {
      const std::string message = busy.what();
      EXPECT_NE(message.find(dir), std::string::npos) << message;
      EXPECT_NE(message.find("pid " + std::to_string(getpid())), std::string::npos) << message;
    }
    // another process is refused too (flock(2) locks are per open file, across processes)
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      try {
        const OutputFolderLock other(dir);
        _exit(10);
      } catch (const OutputFolderBusy&) {
        _exit(0);
      } catch (...) {
        _exit(11);
      }
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  }
  EXPECT_FALSE(std::filesystem::exists(lock_file));  // released: removed
  const OutputFolderLock again(dir);
  EXPECT_TRUE(std::filesystem::exists(lock_file));
}

TEST(OutputFiles, NumbersAreFormattedStably) {
  EXPECT_EQ(formatNumber(0.1), "0.1");
  EXPECT_EQ(formatNumber(-0.0), "0");
  EXPECT_EQ(formatNumber(1.0 / 3.0), "0.3333333333");
  EXPECT_EQ(formatNumber(1.025e7), "10250000");
  EXPECT_EQ(formatNumber(6.4e19), "6.4e+19");
  EXPECT_EQ(formatNumber(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(formatNumber(-HUGE_VAL), "-inf");
}

TEST(OutputFiles, CsvNumbersAreTheShortestTextThatReadsBack) {
  // expected texts: Python's repr (shortest round-trip, David Gay's algorithm), exponent in
  // C's form; and the text shortest of the fixed and scientific forms
  EXPECT_EQ(formatCsvNumber(0.1), "0.1");
  EXPECT_EQ(formatCsvNumber(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(formatCsvNumber(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(formatCsvNumber(-2.0 / 3.0), "-0.6666666666666666");
  EXPECT_EQ(formatCsvNumber(1.025e7), "10250000");
  EXPECT_EQ(formatCsvNumber(6.4e19), "6.4e+19");
  EXPECT_EQ(formatCsvNumber(5e-324), "5e-324");
  EXPECT_EQ(formatCsvNumber(-std::numeric_limits<double>::max()), "-1.7976931348623157e+308");
  EXPECT_EQ(formatCsvNumber(-0.0), "0");
  EXPECT_EQ(formatCsvNumber(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(formatCsvNumber(HUGE_VAL), "inf");
  EXPECT_EQ(formatCsvNumber(-HUGE_VAL), "-inf");
}

TEST(OutputFiles, EveryFiniteDoubleReadsBackFromItsCsvText) {
  // random bit patterns (every exponent, subnormals included), fixed seed
  std::mt19937_64 bits(20261215);
  int checked = 0;
  for (int i = 0; i < 200000; ++i) {
    const std::uint64_t b = bits();
    double value;
    std::memcpy(&value, &b, sizeof value);
    if (!std::isfinite(value) || value == 0.0) continue;
    const std::string text = formatCsvNumber(value);
    const double back = std::strtod(text.c_str(), nullptr);
    ASSERT_EQ(std::memcmp(&back, &value, sizeof value), 0) << text;
    ++checked;
  }
  EXPECT_GT(checked, 190000);
  std::string line = csvLine(std::vector<double>{1.0 / 7.0, -1e-300});
  EXPECT_EQ(line, formatCsvNumber(1.0 / 7.0) + "," + formatCsvNumber(-1e-300) + "\n");
}

TEST(OutputFiles, CsvBytesAndParse) {
  CsvTable table({"time_s", "roll_deg"});
  table.addRow({0.0, 1.5});
  table.addRow({0.1, -2.0 / 3.0});
  const std::string text = table.toString();
  EXPECT_EQ(text, "time_s,roll_deg\n0,1.5\n0.1,-0.6666666666666666\n");
  const CsvTable back = CsvTable::parse(text, "t.csv");
  EXPECT_EQ(back.getColumns(), table.getColumns());
  EXPECT_EQ(back.toString(), text);
  EXPECT_THROW(CsvTable::parse("a,b\n1\n", "bad.csv"), std::runtime_error);
}

}  // namespace
}  // namespace shipmotion
