// Result files: atomic writes and CSV tables with byte-stable formatting, so that identical
// inputs give identical files (JSON documents: src/core/json.h).
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace shipmotion {

// a file written under a unique temporary name in its own folder (mkstemp: .NAME.XXXXXX)
// and renamed to its name by commit() (atomic on POSIX file systems): a reader never sees
// a half-written file, and two writers of one path never share a temporary, so the file
// left is one writer's whole file. Creates missing parent directories. Destroyed without
// commit(), the temporary is removed and the path is left as it was. Every failure throws
// std::runtime_error naming the path and the system error.
class AtomicFile {
 public:
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  // appends text (buffered).
  void write(const std::string& text);
  // flushes, closes and renames the temporary to the path.
  void commit();
  const std::string& getPath() const { return path_; }

 private:
  std::string path_, tmp_;
  std::FILE* file_ = nullptr;
};

// the whole content through an AtomicFile.
void writeFileAtomic(const std::string& path, const std::string& content);

// thrown by OutputFolderLock when another live process holds the folder.
class OutputFolderBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// an exclusive lock on an output folder (created if missing) for as long as the object
// lives: flock(2) on DIR/.shipmotion.lock, which holds the owner's pid and is removed on
// release. The kernel drops the lock when its process dies, so a killed run never leaves
// the folder locked. A second lock on the same folder, from this process or another,
// throws OutputFolderBusy naming the folder and the holder's pid.
class OutputFolderLock {
 public:
  explicit OutputFolderLock(const std::string& dir);
  ~OutputFolderLock();
  OutputFolderLock(const OutputFolderLock&) = delete;
  OutputFolderLock& operator=(const OutputFolderLock&) = delete;
  // the lock file's name inside the folder.
  static const char* fileName() { return ".shipmotion.lock"; }

 private:
  std::string path_;
  int fd_ = -1;
};

// reads a whole file; throws std::runtime_error naming the path when it cannot.
std::string readFile(const std::string& path);

// a number as a CSV cell: printf "%.10g", "-0" written as "0", non-finite as "nan", "inf",
// "-inf".
std::string formatNumber(double value);

// a number as a CSV cell of a table of results (timeseries.csv and every CsvTable row): the
// shortest text that reads back as the same double (std::to_chars), "-0" written as "0",
// non-finite as "nan", "inf", "-inf". Identical values give identical text.
std::string formatCsvNumber(double value);
// appends formatCsvNumber(value) to out without a temporary string.
void appendCsvNumber(std::string& out, double value);

// one CSV line: the cells comma separated and "\n"; numbers formatted by formatCsvNumber.
std::string csvLine(const std::vector<std::string>& cells);
std::string csvLine(const std::vector<double>& values);

// a table with a header row; column names carry their unit (time_s, roll_deg, ...).
class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> columns);
  const std::vector<std::string>& getColumns() const { return columns_; }
  size_t getRowCount() const { return rows_.size(); }
  const std::vector<std::string>& getRow(size_t i) const { return rows_[i]; }
  // one value per column, formatted by formatCsvNumber; aborts on a column count mismatch.
  void addRow(const std::vector<double>& values);
  // cells already formatted (text cells must not contain commas, quotes or newlines).
  void addTextRow(std::vector<std::string> cells);
  // header and rows, comma separated, "\n" line ends (each line as csvLine()).
  std::string toString() const;
  void write(const std::string& path) const;
  // parses toString()'s format (no quoting); throws std::runtime_error on ragged rows.
  static CsvTable parse(const std::string& text, const std::string& what);

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace shipmotion
