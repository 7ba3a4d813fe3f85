// ctest-labels: unit
// CsvNumberWriter (src/core/csv_number_writer.h): the file is the header and each row as
// CsvTable formats it, whether the rows were written in the caller's thread (a short file)
// or by the writer's own (from the first full block on, with the queue full at times), and a
// write that fails on the thread is thrown to the caller.
#include "src/core/csv_number_writer.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

std::string freshPath(const std::string& name) {
  const auto dir = ::shipmotion::testing::testTempRoot() / ("csv_number_writer_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return (dir / "table.csv").string();
}

// row i of a table of 3 columns: a count, a value of every magnitude, a repeated value
std::vector<double> row(size_t i) {
  const double x = static_cast<double>(i);
  return {x, std::sin(x) * std::pow(10.0, static_cast<double>(i % 17) - 8.0),
          i % 10 < 5 ? 0.25 : -1e300};
}

// n rows through the writer, and the same rows as a CsvTable's text
struct Written {
  std::string file, table;
  bool background;
};

Written writeRows(const std::string& name, size_t n) {
  const std::string path = freshPath(name);
  CsvTable table({"count", "value", "repeated"});
  CsvNumberWriter writer(path, csvLine(table.getColumns()), 3);
  for (size_t i = 0; i < n; ++i) {
    writer.add(row(i));
    table.addRow(row(i));
  }
  const bool background = writer.isInBackground();
  writer.commit();
  return {readFile(path), table.toString(), background};
}

TEST(CsvNumberWriter, AShortFileIsWrittenInTheCallersThreadWithTheTablesBytes) {
  const Written written = writeRows("short", CsvNumberWriter::kChunkRows - 1);
  EXPECT_FALSE(written.background);
  EXPECT_EQ(written.file, written.table);
}

TEST(CsvNumberWriter, ALongFileIsWrittenByItsThreadWithTheSameBytes) {
  // more blocks than the queue holds, and a partial block at the end
  const size_t n = CsvNumberWriter::kChunkRows * (3 * CsvNumberWriter::kQueuedChunks) + 17;
  const Written written = writeRows("long", n);
  EXPECT_TRUE(written.background);
  EXPECT_EQ(written.file, written.table);
}

TEST(CsvNumberWriter, RefusesARowOfTheWrongLength) {
  CsvNumberWriter writer(freshPath("ragged"), "a,b\n", 2);
  EXPECT_THROW(writer.add({1.0, 2.0, 3.0}), std::logic_error);
}

TEST(CsvNumberWriter, AWriteThatFailsOnItsThreadIsThrownToTheCaller) {
  // a full disk without root, as in output_files_test: RLIMIT_FSIZE in a child process makes
  // write(2) fail (EFBIG) beyond 64 KiB, about 2,000 rows in (32 bytes a row); the child
  // reports by exit status whether add() threw the error naming the file within the blocks
  // the thread can be behind (the queue's 4, the one it writes, the one being filled: 192
  // rows), so the run stops there, and not commit() at the end of 50,000 rows
  const std::string path = freshPath("file_size_limit");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{65536, 65536};
    setrlimit(RLIMIT_FSIZE, &limit);
    int code = 0;
    size_t added = 0;
    try {
      CsvNumberWriter writer(path, "count,value,repeated\n", 3);
      for (; added < 50000; ++added) writer.add(row(added));
      code = 12;  // not thrown by add()
      writer.commit();
      code = 10;  // no error at all
    } catch (const std::runtime_error& error) {
      if (std::string(error.what()).find("cannot write '" + path + "'") == std::string::npos)
        code = 11;
      else if (code == 0 && added > 4000)
        code = 13;
    }
    _exit(code);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "10: no error; 11: the message does not name the file; "
                                       "12: thrown by commit(), not add(); 13: thrown late";
  EXPECT_FALSE(std::filesystem::exists(path));  // never renamed into place
}

}  // namespace
}  // namespace shipmotion
